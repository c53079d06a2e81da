// Embree 3 behind Accel, and the self-intersection error bound.
//
// Error analysis of the offset (why spawned rays never re-hit the surface they leave):
// * Triangles. Embree intersects in single precision. A ray origin o is rounded to float,
//   moving it by ≤ 2⁻²⁴|o_i| per axis; Embree's watertight test then forms v_i − o and the edge
//   functions in float, so the signed plane distance it sees is off by a few ulps of the
//   largest magnitude involved, ≲ 8·2⁻²⁴·M with M = max |coordinate| of the triangle's vertices
//   (p lies in their hull, so |p| ≤ M too). The hit point itself is recomputed in double from
//   the vertices and the barycentrics (so it lies on the triangle's plane to ~2⁻⁵³ M).
//   Offsetting by 2⁻²⁰ M = 16·2⁻²⁴ M along ±ng dominates both, with margin; it is
//   scale-invariant (1e−2, 1, 1e4 scenes behave alike) and at most 1e−6 of the scene's size, so
//   it cannot tunnel through a neighbouring surface that is not closer than that.
//   A shadow ray along a surface at height 2⁻²⁰ M cannot register the surface either: Embree's
//   t = T/den has |T| ≳ 2⁻²⁰ M |Ng| against |den| ≲ 2⁻²⁴ L |Ng| for a segment of length L ≤ 4M,
//   giving t ≥ 4 > tmax = 1 − 1e−6.
// * Spheres are intersected in double with the unrounded ray (it travels in the extended
//   context), so their offset only covers double rounding: 2⁻³² (max|c| + r). The analytic
//   shapes likewise, with 2⁻³² · max |coordinate| of their bounding box (analytic_shape.h).
#include "render/accel.h"

#include <embree3/rtcore.h>
#include <emmintrin.h>

#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/accel_embree.h"
#include "render/alpha.h"

namespace ruleta::render {

namespace {

float to_float_below(double t) {
  if (std::isinf(t)) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(t);
  if (static_cast<double>(f) > t) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

RTCRay to_embree(const Ray& r) {
  RTCRay e;
  // (org, tnear), (dir, time) and (tfar, mask, id, flags) as 16-byte stores: Embree reads them
  // with 16-byte loads, which the CPU cannot forward from four scalar stores still in its store
  // buffer, so each such load waits for the stores to retire. Built field by field, the
  // Accel replay of render_bench runs at 70–78 % of raw Embree on the Cornell box, not 82–85 %.
  const __m128 o =
      _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(&r.o.x)), _mm_cvtpd_ps(_mm_set_sd(r.o.z)));
  const __m128 d =
      _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(&r.d.x)), _mm_cvtpd_ps(_mm_set_sd(r.d.z)));
  const __m128i rest = _mm_set_epi32(0, 0, -1, std::bit_cast<int>(to_float_below(r.tmax)));
  _mm_storeu_ps(&e.org_x, o);
  _mm_storeu_ps(&e.dir_x, d);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(&e.tfar), rest);
  return e;
}

}  // namespace

Accel::Accel(bool robust) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  if (robust) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
}

Accel::~Accel() {
  if (scene_) rtcReleaseScene(scene_);
  for (Object& o : objects_) rtcReleaseScene(o.scene);
  if (device_) rtcReleaseDevice(device_);
}

void Accel::grow_bounds(Vec3 lo, Vec3 hi) {
  lo_ = {std::min(lo_.x, lo.x), std::min(lo_.y, lo.y), std::min(lo_.z, lo.z)};
  hi_ = {std::max(hi_.x, hi.x), std::max(hi_.y, hi.y), std::max(hi_.z, hi.z)};
}

int Accel::add_mesh(TriangleMeshShape mesh) {
  if (committed_) throw std::logic_error("Accel: add_mesh after commit");
  mesh.validate();
  mesh.alpha = alpha_test(mesh.alpha);
  meshes_.push_back(std::move(mesh));
  const TriangleMeshShape& m = meshes_.back();
  const unsigned id = attach_triangle_mesh(device_, scene_, m);
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const Vec3 p{m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
    grow_bounds(p, p);
  }
  if (id != entries_.size()) throw std::logic_error("Accel: unexpected Embree geometry id");
  entries_.push_back({GeometryKind::triangle_mesh, meshes_.size() - 1});
  frames_.push_back(triangle_frames(m));
  return static_cast<int>(id);
}

int Accel::add_sphere(SphereShape sphere) {
  if (committed_) throw std::logic_error("Accel: add_sphere after commit");
  sphere.validate();
  sphere.alpha = alpha_test(sphere.alpha);
  spheres_.push_back(sphere);
  SphereShape* s = &spheres_.back();
  const unsigned id = attach_user_geometry(device_, scene_, s, sphere_bounds, sphere_intersect,
                                           sphere_occluded, "add_sphere");
  if (id != entries_.size()) throw std::logic_error("Accel: unexpected Embree geometry id");
  entries_.push_back({GeometryKind::sphere, spheres_.size() - 1});
  const Vec3 r{s->radius, s->radius, s->radius};
  grow_bounds(s->center - r, s->center + r);
  return static_cast<int>(id);
}

int Accel::add_analytic(std::shared_ptr<const AnalyticShape> shape) {
  if (committed_) throw std::logic_error("Accel: add_analytic after commit");
  if (!shape) throw std::invalid_argument("Accel: null analytic shape");
  analytics_.push_back(std::move(shape));
  const AnalyticShape* s = analytics_.back().get();
  const unsigned id = attach_user_geometry(device_, scene_, const_cast<AnalyticShape*>(s),
                                           analytic_bounds, analytic_intersect, analytic_occluded,
                                           "add_analytic", s->primitive_count());
  if (id != entries_.size()) throw std::logic_error("Accel: unexpected Embree geometry id");
  entries_.push_back({GeometryKind::analytic, analytics_.size() - 1});
  grow_bounds(s->bounds_lower(), s->bounds_upper());
  return static_cast<int>(id);
}

void Accel::commit() {
  rtcCommitScene(scene_);
  throw_on_error(device_, "commit");
  committed_ = true;
  if (entries_.empty()) {
    center_ = {};
    radius_ = 0.0;
  } else {
    center_ = (lo_ + hi_) * 0.5;
    radius_ = 0.5 * length(hi_ - lo_);
  }
}

const TriangleMeshShape& Accel::mesh(int geometry) const {
  const Entry& e = entries_.at(geometry);
  if (e.kind != GeometryKind::triangle_mesh)
    throw std::invalid_argument("Accel: geometry is not a mesh");
  return meshes_[e.index];
}

const SphereShape& Accel::sphere(int geometry) const {
  const Entry& e = entries_.at(geometry);
  if (e.kind != GeometryKind::sphere)
    throw std::invalid_argument("Accel: geometry is not a sphere");
  return spheres_[e.index];
}

const AnalyticShape& Accel::analytic(int geometry) const {
  const Entry& e = entries_.at(geometry);
  if (e.kind != GeometryKind::analytic)
    throw std::invalid_argument("Accel: geometry is not an analytic shape");
  return *analytics_[e.index];
}

namespace {
// Builds the interaction of an Embree hit where it is wanted: its conversion returns a prvalue,
// so std::optional's in_place constructor and std::construct_at initialise their storage from
// it directly (guaranteed copy elision); a SurfaceInteraction assigned or passed by value
// costs a copy of all 224 bytes.
struct BuildInteraction {
  const std::deque<TriangleMeshShape>& meshes;
  const std::vector<TriangleFrames>& frames;
  const std::deque<SphereShape>& spheres;
  const std::vector<std::shared_ptr<const AnalyticShape>>& analytics;
  GeometryKind kind;
  std::size_t index;
  const RTCHit& hit;
  const Ray& ray;
  double sphere_t;
  operator SurfaceInteraction() const {
    SurfaceInteraction si =
        kind == GeometryKind::triangle_mesh
            // Embree: p = (1 − u − v) v0 + u v1 + v v2.
            ? triangle_interaction(meshes[index], frames[index][hit.primID], hit.primID,
                                   1.0 - double(hit.u) - double(hit.v), double(hit.u), ray)
            : kind == GeometryKind::sphere
                  ? sphere_interaction(spheres[index], ray, sphere_t)
                  : analytics[index]->primitive_interaction(ray, sphere_t, hit.primID);
    si.geometry = static_cast<int>(hit.geomID);
    return si;
  }
};
}  // namespace

// The closest hit of `ray` (Embree's record, and the double-precision sphere distance).
bool Accel::closest_hit(const Ray& ray, RTCRayHit& rh, double& sphere_t) const {
  if (log_) [[unlikely]] {
    log_->rays.push_back(ray);
    log_->shadow.push_back(false);
  }
  QueryContext qc;
  rtcInitIntersectContext(&qc.context);
  qc.ray = &ray;
  qc.sphere_t = kInfinity;
  rh.ray = to_embree(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &qc.context, &rh);
  sphere_t = qc.sphere_t;
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

std::optional<SurfaceInteraction> Accel::intersect(const Ray& ray) const {
  RTCRayHit rh;
  double sphere_t;
  if (!closest_hit(ray, rh, sphere_t)) return std::nullopt;
  if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) [[unlikely]]
    return instance_interaction(rh.hit, ray);
  const Entry& e = entries_[rh.hit.geomID];
  return std::optional<SurfaceInteraction>(
      std::in_place, BuildInteraction{meshes_, frames_, spheres_, analytics_, e.kind, e.index,
                                      rh.hit, ray, sphere_t});
}

bool Accel::intersect(const Ray& ray, SurfaceInteraction& out) const {
  RTCRayHit rh;
  double sphere_t;
  if (!closest_hit(ray, rh, sphere_t)) return false;
  if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) [[unlikely]] {
    out = instance_interaction(rh.hit, ray);
    return true;
  }
  const Entry& e = entries_[rh.hit.geomID];
  // SurfaceInteraction is trivially destructible: constructing over `out` ends its lifetime.
  std::construct_at(&out, BuildInteraction{meshes_, frames_, spheres_, analytics_, e.kind, e.index,
                                           rh.hit, ray, sphere_t});
  return true;
}

bool Accel::occluded(const Ray& ray) const {
  if (log_) [[unlikely]] {
    log_->rays.push_back(ray);
    log_->shadow.push_back(true);
  }
  QueryContext qc;
  rtcInitIntersectContext(&qc.context);
  qc.ray = &ray;
  qc.sphere_t = kInfinity;
  RTCRay r = to_embree(ray);
  rtcOccluded1(scene_, &qc.context, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace ruleta::render
