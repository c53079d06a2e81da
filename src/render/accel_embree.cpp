#include "render/accel_embree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/alpha.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::render {

namespace {

// The nearer root of the sphere in (0, ray.tmax) that passes the alpha test (root k hashed as
// primitive k, so both roots of one ray decide independently); `hashed` is the query's ray.
std::optional<double> sphere_alpha_hit(const SphereShape& s, const Ray& ray, const Ray& hashed,
                                       unsigned geometry, unsigned instance) {
  double t[2];
  if (!sphere_roots(s, ray, t[0], t[1])) return std::nullopt;
  for (unsigned k = 0; k < 2; ++k) {
    if (!(t[k] > 0.0 && t[k] < ray.tmax)) continue;
    const Vec3 n = normalize(ray.at(t[k]) - s.center);
    const Vec3 p = s.center + n * s.radius;
    const double a = alpha_value(*s.alpha, p, n, sphere_uv(s, p));
    if (alpha_keeps(a, alpha_hash(hashed, geometry, k, instance))) return t[k];
  }
  return std::nullopt;
}

// The first hit of an analytic shape in (0, ray.tmax) that passes its alpha test (hit k hashed
// as primitive k): past a rejected hit at t the search goes on from t + ε, ε = 2¹² offset / |d|
// (2⁻²⁰ of the shape's scale, far below the gap between its two roots and far above rounding).
std::optional<double> analytic_alpha_hit(const AnalyticShape& s, std::size_t prim, const Ray& ray,
                                         const Ray& hashed, unsigned geometry, unsigned instance) {
  const double eps = 0x1p12 * s.offset() / std::sqrt(dot(ray.d, ray.d));
  double start = 0.0;
  for (unsigned k = 0; k < 4; ++k) {
    const std::optional<double> t =
        s.intersect_primitive(Ray{ray.at(start), ray.d, ray.tmax - start}, prim);
    if (!t) return std::nullopt;
    const double hit = start + *t;
    const SurfaceInteraction si = s.primitive_interaction(ray, hit, prim);
    if (alpha_keeps(alpha_value(*s.alpha, si.p, si.ng, si.uv),
                    alpha_hash(hashed, geometry, static_cast<unsigned>(4 * prim) + k, instance)))
      return hit;
    start = hit + eps;
  }
  return std::nullopt;
}

// The double-precision ray of a user-geometry query, cut at the closest hit so far.
Ray user_ray(const RTCIntersectFunctionNArguments* args) {
  const auto* qc = reinterpret_cast<const QueryContext*>(args->context);
  const auto* rh = reinterpret_cast<const RTCRayHit*>(args->rayhit);
  Ray r = *qc->ray;
  r.tmax = std::min(r.tmax, static_cast<double>(rh->ray.tfar));
  return r;
}

// A user-geometry hit at double-precision distance t: Embree's record (tfar rounded to float,
// ids) and the exact t in the query context.
void record_user_hit(const RTCIntersectFunctionNArguments* args, double t) {
  auto* qc = reinterpret_cast<QueryContext*>(args->context);
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  rh->ray.tfar = static_cast<float>(t);
  rh->hit.u = rh->hit.v = 0.0f;
  rh->hit.Ng_x = rh->hit.Ng_y = 0.0f;
  rh->hit.Ng_z = 1.0f;
  rh->hit.primID = args->primID;
  rh->hit.geomID = args->geomID;
  rh->hit.instID[0] = args->context->instID[0];
  qc->sphere_t = t;
}

}  // namespace

void throw_on_error(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(e) + " in " + what);
}

unsigned attach_triangle_mesh(RTCDevice device, RTCScene scene, const TriangleMeshShape& m) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertex_count()));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangle_count()));
  if (!v || !ix) {
    rtcReleaseGeometry(g);
    throw_on_error(device, "add_mesh");
    throw std::runtime_error("Embree: cannot allocate mesh buffers");
  }
  std::copy(m.positions.begin(), m.positions.end(), v);
  std::copy(m.indices.begin(), m.indices.end(), ix);
  if (m.alpha) {  // opaque meshes have no filter: Embree's fast path
    rtcSetGeometryUserData(g, const_cast<TriangleMeshShape*>(&m));
    rtcSetGeometryIntersectFilterFunction(g, mesh_alpha_filter);
    rtcSetGeometryOccludedFilterFunction(g, mesh_alpha_filter);
  }
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  throw_on_error(device, "add_mesh");
  return id;
}

TriangleFrames triangle_frames(const TriangleMeshShape& m) {
  TriangleFrames frames;  // reserved, not value-initialised: no memset of it first
  frames.reserve(m.triangle_count());
  for (std::size_t i = 0; i < m.triangle_count(); ++i) frames.push_back(triangle_frame(m, i));
  return frames;
}

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  // Enlarged by a relative 2⁻²⁰ so the float boxes never cut off the double sphere.
  const double pad = s->radius * (1.0 + 0x1p-20) + 0x1p-20 * max_abs_component(s->center);
  RTCBounds* b = args->bounds_o;
  b->lower_x = static_cast<float>(s->center.x - pad);
  b->lower_y = static_cast<float>(s->center.y - pad);
  b->lower_z = static_cast<float>(s->center.z - pad);
  b->upper_x = static_cast<float>(s->center.x + pad);
  b->upper_y = static_cast<float>(s->center.y + pad);
  b->upper_z = static_cast<float>(s->center.z + pad);
  b->lower_x = std::nextafter(b->lower_x, -1e38f);
  b->lower_y = std::nextafter(b->lower_y, -1e38f);
  b->lower_z = std::nextafter(b->lower_z, -1e38f);
  b->upper_x = std::nextafter(b->upper_x, 1e38f);
  b->upper_y = std::nextafter(b->upper_y, 1e38f);
  b->upper_z = std::nextafter(b->upper_z, 1e38f);
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  const auto* qc = reinterpret_cast<const QueryContext*>(args->context);
  const Ray r = user_ray(args);
  const std::optional<double> t =
      s->alpha ? sphere_alpha_hit(*s, r, *qc->ray, args->geomID, args->context->instID[0])
               : intersect(*s, r);
  if (t) record_user_hit(args, *t);
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  auto* qc = reinterpret_cast<QueryContext*>(args->context);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  const bool hit =
      s->alpha ? sphere_alpha_hit(*s, *qc->ray, *qc->ray, args->geomID, args->context->instID[0])
                     .has_value()
               : segment_meets_sphere(*s, *qc->ray);
  if (hit) ray->tfar = -std::numeric_limits<float>::infinity();
}

void analytic_bounds(const RTCBoundsFunctionArguments* args) {
  // The world box, padded by a relative 2⁻²⁰ and rounded outward to float.
  const auto* s = static_cast<const AnalyticShape*>(args->geometryUserPtr);
  Vec3 lo, hi;
  s->primitive_bounds(args->primID, lo, hi);
  const double pad = 0x1p-20 * (std::max(max_abs_component(lo), max_abs_component(hi)) +
                                max_abs_component(hi - lo));
  RTCBounds* b = args->bounds_o;
  b->lower_x = std::nextafter(static_cast<float>(lo.x - pad), -1e38f);
  b->lower_y = std::nextafter(static_cast<float>(lo.y - pad), -1e38f);
  b->lower_z = std::nextafter(static_cast<float>(lo.z - pad), -1e38f);
  b->upper_x = std::nextafter(static_cast<float>(hi.x + pad), 1e38f);
  b->upper_y = std::nextafter(static_cast<float>(hi.y + pad), 1e38f);
  b->upper_z = std::nextafter(static_cast<float>(hi.z + pad), 1e38f);
}

void analytic_intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* s = static_cast<const AnalyticShape*>(args->geometryUserPtr);
  const auto* qc = reinterpret_cast<const QueryContext*>(args->context);
  const Ray r = user_ray(args);
  const std::optional<double> t = s->alpha
                                      ? analytic_alpha_hit(*s, args->primID, r, *qc->ray,
                                                           args->geomID, args->context->instID[0])
                                      : s->intersect_primitive(r, args->primID);
  if (t) record_user_hit(args, *t);
}

void analytic_occluded(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* s = static_cast<const AnalyticShape*>(args->geometryUserPtr);
  auto* qc = reinterpret_cast<QueryContext*>(args->context);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  const bool hit = s->alpha ? analytic_alpha_hit(*s, args->primID, *qc->ray, *qc->ray, args->geomID,
                                                 args->context->instID[0])
                                  .has_value()
                            : s->intersect_primitive(*qc->ray, args->primID).has_value();
  if (hit) ray->tfar = -std::numeric_limits<float>::infinity();
}

unsigned attach_user_geometry(RTCDevice device, RTCScene scene, void* data,
                              RTCBoundsFunction bounds, RTCIntersectFunctionN intersect,
                              RTCOccludedFunctionN occluded, const char* what, std::size_t count) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(count));
  rtcSetGeometryUserData(g, data);
  rtcSetGeometryBoundsFunction(g, bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, intersect);
  rtcSetGeometryOccludedFunction(g, occluded);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  throw_on_error(device, what);
  return id;
}

void mesh_alpha_filter(const RTCFilterFunctionNArguments* args) {
  const auto* m = static_cast<const TriangleMeshShape*>(args->geometryUserPtr);
  const auto* qc = reinterpret_cast<const QueryContext*>(args->context);
  const std::optional<double> constant = m->alpha->constant();
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    double a;
    if (constant) {
      a = *constant;
    } else {
      const double b1 = RTCHitN_u(args->hit, args->N, i), b2 = RTCHitN_v(args->hit, args->N, i);
      const double b0 = 1.0 - b1 - b2;
      const Triangle tri = triangle(*m, prim);
      a = alpha_value(*m->alpha, tri.point({b0, b1}),
                      normalize(cross(tri.p0 - tri.p2, tri.p1 - tri.p2)),
                      triangle_uv(*m, prim, b0, b1));
    }
    const unsigned geometry = RTCHitN_geomID(args->hit, args->N, i);
    const unsigned instance = RTCHitN_instID(args->hit, args->N, i, 0);
    if (!alpha_keeps(a, alpha_hash(*qc->ray, geometry, prim, instance))) args->valid[i] = 0;
  }
}

}  // namespace ruleta::render
