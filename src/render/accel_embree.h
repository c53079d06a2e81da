// The Embree side of Accel (accel.cpp): triangle meshes as Embree triangles, spheres and analytic
// shapes as user geometry intersected in double precision, and the alpha tests of cut-out
// shapes (render/alpha.h). Internal to Accel.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "render/geometry.h"
#include "render/shapes/analytic_shape.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::render {

// RTCIntersectContext extended with the double-precision world-space ray and the best hit of
// user geometry (a sphere or an analytic shape); every Accel query passes one, so the callbacks
// may cast their context to it.
struct QueryContext {
  RTCIntersectContext context;  // first member: Embree passes &context to the callbacks
  const Ray* ray;
  double sphere_t;
};

// std::runtime_error naming `what` when Embree reports an error.
void throw_on_error(RTCDevice device, const char* what);

// Attaches the mesh (validated, at a stable address) to `scene` as Embree triangles, with the
// alpha filters below when mesh.alpha is set; returns its geometry id.
unsigned attach_triangle_mesh(RTCDevice device, RTCScene scene, const TriangleMeshShape& mesh);
// triangle_frame of every triangle.
TriangleFrames triangle_frames(const TriangleMeshShape& mesh);

// User geometry of one SphereShape (geometry user data: the SphereShape). With an alpha
// texture, a root whose alpha test fails is skipped for the next one.
void sphere_bounds(const RTCBoundsFunctionArguments* args);
void sphere_intersect(const RTCIntersectFunctionNArguments* args);
void sphere_occluded(const RTCOccludedFunctionNArguments* args);

// `count` primitives of user geometry with their callbacks, attached to `scene`; its geometry
// id.
unsigned attach_user_geometry(RTCDevice device, RTCScene scene, void* data,
                              RTCBoundsFunction bounds, RTCIntersectFunctionN intersect,
                              RTCOccludedFunctionN occluded, const char* what,
                              std::size_t count = 1);

// User geometry of one AnalyticShape, primitive by primitive (geometry user data: the shape). With
// an alpha texture, the search goes on past a hit whose alpha test fails (pbrt-v4 spawns a ray past
// it).
void analytic_bounds(const RTCBoundsFunctionArguments* args);
void analytic_intersect(const RTCIntersectFunctionNArguments* args);
void analytic_occluded(const RTCOccludedFunctionNArguments* args);

// Intersection and occlusion filter of a triangle mesh with an alpha texture (geometry user
// data: the TriangleMeshShape): rejects each hit whose alpha test fails, with p and uv of the
// hit from Embree's barycentrics, p = (1 − u − v) v0 + u v1 + v v2.
void mesh_alpha_filter(const RTCFilterFunctionNArguments* args);

}  // namespace ruleta::render
