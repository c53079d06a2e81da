// Accel's objects and instances (pbrt-v4's ObjectBegin / ObjectInstance) through Embree
// instance geometries; see accel.h.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/accel.h"
#include "render/accel_embree.h"
#include "render/alpha.h"

namespace ruleta::render {

int Accel::add_object() {
  if (committed_) throw std::logic_error("Accel: add_object after commit");
  Object& o = objects_.emplace_back();
  o.scene = rtcNewScene(device_);
  rtcSetSceneFlags(o.scene, rtcGetSceneFlags(scene_));
  rtcSetSceneBuildQuality(o.scene, RTC_BUILD_QUALITY_HIGH);
  throw_on_error(device_, "add_object");
  return object_count() - 1;
}

void Accel::add_object_mesh(int object, TriangleMeshShape mesh) {
  Object& o = objects_.at(std::size_t(object));
  if (o.committed) throw std::logic_error("Accel: add_object_mesh after the object's instance");
  if (!mesh.emitters.empty()) throw std::invalid_argument("Accel: meshes of an object cannot emit");
  mesh.validate();
  mesh.alpha = alpha_test(mesh.alpha);
  o.meshes.push_back(std::move(mesh));
  const TriangleMeshShape& m = o.meshes.back();
  const unsigned id = attach_triangle_mesh(device_, o.scene, m);
  if (id != o.meshes.size() - 1) throw std::logic_error("Accel: unexpected Embree geometry id");
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const Vec3 p{m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
    o.lo = {std::min(o.lo.x, p.x), std::min(o.lo.y, p.y), std::min(o.lo.z, p.z)};
    o.hi = {std::max(o.hi.x, p.x), std::max(o.hi.y, p.y), std::max(o.hi.z, p.z)};
  }
  o.frames.push_back(triangle_frames(m));
}

int Accel::add_instance(int object, const Transform& world_from_object,
                        const Transform& object_from_world) {
  if (committed_) throw std::logic_error("Accel: add_instance after commit");
  Object& o = objects_.at(std::size_t(object));
  if (!o.committed) {
    rtcCommitScene(o.scene);
    throw_on_error(device_, "add_instance");
    o.committed = true;
  }
  RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, o.scene);
  rtcSetGeometryTimeStepCount(g, 1);
  // RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR: element (row r, column c) at 3c + r.
  float xfm[12];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(world_from_object.m[r][c]);
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene_, g);
  rtcReleaseGeometry(g);
  throw_on_error(device_, "add_instance");
  if (id != entries_.size()) throw std::logic_error("Accel: unexpected Embree geometry id");
  entries_.push_back({GeometryKind::instance, instances_.size()});
  instances_.push_back({std::size_t(object), world_from_object, object_from_world});
  if (!o.meshes.empty())
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner{k & 1 ? o.hi.x : o.lo.x, k & 2 ? o.hi.y : o.lo.y, k & 4 ? o.hi.z : o.lo.z};
      const Vec3 w = world_from_object.point(corner);
      grow_bounds(w, w);
    }
  return static_cast<int>(id);
}

std::size_t Accel::stored_triangle_count() const {
  std::size_t n = 0;
  for (const auto& m : meshes_) n += m.triangle_count();
  for (const auto& o : objects_)
    for (const auto& m : o.meshes) n += m.triangle_count();
  return n;
}

SurfaceInteraction Accel::instance_interaction(const RTCHit& hit, const Ray& ray) const {
  const Instance& in = instances_[entries_[hit.instID[0]].index];
  const Object& o = objects_[in.object];
  const TriangleMeshShape& m = o.meshes[hit.geomID];
  const TriangleFrame& frame = o.frames[hit.geomID][hit.primID];
  // An affine map keeps the ray parameter: o + t d ↦ M o + t M d.
  const Ray local{in.object_from_world.point(ray.o), in.object_from_world.vector(ray.d), ray.tmax};
  // Embree: p = (1 − u − v) v0 + u v1 + v v2.
  SurfaceInteraction si = triangle_interaction(
      m, frame, hit.primID, 1.0 - double(hit.u) - double(hit.v), double(hit.u), local);
  const Transform& M = in.world_from_object;
  si.p = M.point(si.p);
  // Normals are covectors: n ↦ (M⁻¹)ᵀ n.
  si.ng = normalize(in.object_from_world.transpose_vector(si.ng));
  si.ns = normalize(in.object_from_world.transpose_vector(si.ns));
  si.dpdu = M.vector(si.dpdu);
  si.dpdv = M.vector(si.dpdv);
  si.shading = !m.uvs.empty() && frame.has_dpdu ? Frame::from_normal_tangent(si.ns, si.dpdu)
                                                : Frame::from_normal(si.ns);
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  si.wo = -ray.d * inv_len;
  si.t = dot(si.p - ray.o, ray.d) * (inv_len * inv_len);
  // The offset of the triangle's world-space vertices (Triangle::offset, accel.cpp).
  const Triangle tri = triangle(m, hit.primID);
  si.offset =
      0x1p-20 * std::max({max_abs_component(M.point(tri.p0)), max_abs_component(M.point(tri.p1)),
                          max_abs_component(M.point(tri.p2))});
  si.geometry = static_cast<int>(hit.instID[0]);
  return si;
}

}  // namespace ruleta::render
