// Accel: the scene's ray queries through Embree 3 — triangle meshes as Embree triangles, spheres
// and the analytic shapes (disk, cylinder, bilinear patch meshes) as Embree user geometry with
// our double-precision intersectors — returning double-precision SurfaceInteractions.
//
// Queries are thread-safe after commit(): every call builds its own RTCIntersectContext
// (extended with the double-precision ray, so sphere and analytic-shape hits never see the float
// rounding of the ray). Self-intersection: SurfaceInteraction::offset carries an error bound
// (accel.cpp), and spawn_ray / spawn_ray_to move the origin by it.
//
// Alpha cut-outs (render/alpha.h): a mesh whose `alpha` is set gets Embree intersection and
// occlusion filters (accel_embree.h) that ignore the hits its alpha test rejects, and a sphere
// or an analytic shape with one applies it in its intersector; opaque shapes have none, so
// their queries cost what they cost without cut-outs.
//
// Instancing (accel_instances.cpp): an object is an Embree scene of its own holding triangle
// meshes in object space, committed once, at its first instance; each instance is an Embree
// instance geometry of the top-level scene with its affine transform, so an instance costs
// O(1) memory (the triangles are stored once per object). A hit through an instance is built in
// object space and mapped to world space: p and dp/du, dp/dv by the transform M, the normals by
// M⁻ᵀ (normalised), the offset from the world positions of the triangle's vertices, as for a
// world-space mesh. Hits on world-space geometry pay one predictable branch for this.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "render/geometry.h"
#include "render/interaction.h"
#include "render/shapes/analytic_shape.h"
#include "render/shapes/sphere.h"
#include "render/shapes/triangle_mesh.h"
#include "render/transform.h"

struct RTCDeviceTy;
struct RTCSceneTy;
struct RTCRayHit;
struct RTCHit;

namespace ruleta::render {

enum class GeometryKind { triangle_mesh, sphere, analytic, instance };

class Accel {
 public:
  // robust: Embree's RTC_SCENE_FLAG_ROBUST (watertight traversal, no hits lost on shared
  // edges; ~20 % slower shadow rays on the Cornell box). The default, for correctness.
  explicit Accel(bool robust = true);
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  // Add shapes before commit(); each returns its geometry id (0, 1, 2, … in order). The shapes
  // are validated (std::invalid_argument) and stored; their addresses stay stable. A constant
  // alpha ≥ 1 is dropped (the shape is opaque).
  int add_mesh(TriangleMeshShape mesh);
  int add_sphere(SphereShape sphere);
  // The shape is shared with its area light (DiffuseAreaLight), if it has one.
  int add_analytic(std::shared_ptr<const AnalyticShape> shape);
  // Builds the BVH. Queries are valid only after commit; adding afterwards throws.
  void commit();

  // Objects (pbrt-v4's ObjectBegin … ObjectEnd): add_object returns the object's id (0, 1, …);
  // add_object_mesh adds a mesh in object space (emitters are not supported in objects and
  // must be empty); add_instance places the object by world_from_object (object_from_world its
  // inverse) and returns the instance's geometry id. An object takes no meshes after its first
  // instance (std::logic_error).
  int add_object();
  void add_object_mesh(int object, TriangleMeshShape mesh);
  int add_instance(int object, const Transform& world_from_object,
                   const Transform& object_from_world);
  int object_count() const { return static_cast<int>(objects_.size()); }
  // Triangles stored in meshes, world and object ones, each counted once whatever the number
  // of instances.
  std::size_t stored_triangle_count() const;

  // The closest hit in (0, ray.tmax), or nullopt.
  std::optional<SurfaceInteraction> intersect(const Ray& ray) const;
  // The same, written into `out` (untouched when there is no hit): for callers that keep the
  // interaction inside a larger record (BDPT's path vertices), so it is built there.
  bool intersect(const Ray& ray, SurfaceInteraction& out) const;
  // Whether anything is hit in (0, ray.tmax) (shadow rays).
  bool occluded(const Ray& ray) const;

  // Benchmarks only (bench/render_bench.cpp): while a log is set, every query appends its ray
  // and kind, so a render pass can be replayed through raw Embree. Not synchronised: log
  // from one thread at a time. nullptr (the default) stops logging.
  struct RayLog {
    std::vector<Ray> rays;
    std::vector<bool> shadow;  // occluded() query (else intersect())
  };
  void set_ray_log(RayLog* log) { log_ = log; }

  // Bounding sphere of all geometry (center of the bounding box, half its diagonal).
  Vec3 bounds_center() const { return center_; }
  double bounds_radius() const { return radius_; }

  int geometry_count() const { return static_cast<int>(entries_.size()); }
  GeometryKind kind(int geometry) const { return entries_.at(geometry).kind; }
  const TriangleMeshShape& mesh(int geometry) const;
  const SphereShape& sphere(int geometry) const;
  const AnalyticShape& analytic(int geometry) const;

 private:
  struct Entry {
    GeometryKind kind;
    std::size_t index;
  };
  struct Object {
    RTCSceneTy* scene = nullptr;
    std::deque<TriangleMeshShape> meshes;
    std::vector<TriangleFrames> frames;
    Vec3 lo{kInfinity, kInfinity, kInfinity}, hi{-kInfinity, -kInfinity, -kInfinity};
    bool committed = false;
  };
  struct Instance {
    std::size_t object;
    Transform world_from_object, object_from_world;
  };
  void grow_bounds(Vec3 lo, Vec3 hi);
  bool closest_hit(const Ray& ray, RTCRayHit& rh, double& sphere_t) const;
  // The world-space interaction of a hit through an instance (hit.instID[0] is its geometry).
  SurfaceInteraction instance_interaction(const RTCHit& hit, const Ray& ray) const;

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  bool committed_ = false;
  std::deque<TriangleMeshShape> meshes_;
  std::vector<TriangleFrames> frames_;  // per mesh, per triangle (triangle_frame)
  std::deque<SphereShape> spheres_;
  std::vector<std::shared_ptr<const AnalyticShape>> analytics_;
  std::vector<Entry> entries_;
  std::deque<Object> objects_;
  std::vector<Instance> instances_;
  Vec3 lo_{kInfinity, kInfinity, kInfinity}, hi_{-kInfinity, -kInfinity, -kInfinity};
  Vec3 center_;
  double radius_ = 0.0;
  RayLog* log_ = nullptr;
};

}  // namespace ruleta::render
