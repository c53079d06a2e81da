#include "render/shapes/analytic_shape.h"

#include <algorithm>
#include <cmath>

#include "render/alpha.h"
#include "render/factory_support.h"
#include "render/scene.h"
#include "render/shapes/shape_factory.h"

namespace ruleta::render {

ObjectFrame object_frame(const ShapeContext& ctx) {
  const io::ShapeDescription& s = ctx.shape;
  ObjectFrame f;
  f.to_world = affine(s.object_to_world, s.loc, "shape");
  const auto inv = s.object_to_world.inverse();
  if (!inv) throw io::ParseError(s.loc, "shape '" + s.type + "': singular transform");
  f.to_object = affine(*inv, s.loc, "shape");
  f.reverse_orientation = s.reverse_orientation != s.object_to_world.swaps_handedness();
  return f;
}

void AnalyticShape::set_object_bounds(Vec3 lo, Vec3 hi) {
  lower_ = {kInfinity, kInfinity, kInfinity};
  upper_ = -lower_;
  for (int i = 0; i < 8; ++i) {
    const Vec3 c{i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    const Vec3 w = frame_.to_world.point(c);
    lower_ = {std::min(lower_.x, w.x), std::min(lower_.y, w.y), std::min(lower_.z, w.z)};
    upper_ = {std::max(upper_.x, w.x), std::max(upper_.y, w.y), std::max(upper_.z, w.z)};
  }
  offset_ = 0x1p-32 * std::max(max_abs_component(lower_), max_abs_component(upper_));
}

Ray AnalyticShape::to_object(const Ray& ray) const {
  return Ray{frame_.to_object.point(ray.o), frame_.to_object.vector(ray.d), ray.tmax};
}

Vec3 AnalyticShape::world_normal(Vec3 n) const {
  // Normals transform by the inverse transpose: n_world ∝ (M⁻¹)ᵀ n.
  const Vec3 w = normalize(frame_.to_object.transpose_vector(n));
  return frame_.reverse_orientation ? -w : w;
}

SurfaceInteraction AnalyticShape::world_interaction(const Ray& ray, Vec3 p, Vec3 n, Vec3 dpdu,
                                                    Vec3 dpdv, Vec2 uv) const {
  const Vec3 pw = frame_.to_world.point(p);
  const Vec3 ng = world_normal(n);
  const Vec3 dpdu_w = frame_.to_world.vector(dpdu);
  const double inv_len = 1.0 / std::sqrt(dot(ray.d, ray.d));
  return SurfaceInteraction{.p = pw,
                            .ng = ng,
                            .ns = ng,
                            .shading = Frame::from_normal_tangent(ng, dpdu_w),
                            .uv = uv,
                            .dpdu = dpdu_w,
                            .dpdv = frame_.to_world.vector(dpdv),
                            .wo = -ray.d * inv_len,
                            .t = dot(pw - ray.o, ray.d) * (inv_len * inv_len),
                            .offset = offset_,
                            .material = material,
                            .area_light = emitter,
                            .geometry = -1,
                            .primitive = 0};
}

ShapeSample AnalyticShape::world_sample(Vec3 p, Vec3 n) const {
  return {frame_.to_world.point(p), world_normal(n), offset_, 1.0 / area(), {}, 0.0};
}

void add_analytic_shape(const ShapeContext& ctx, std::shared_ptr<AnalyticShape> shape) {
  const io::ShapeDescription& s = ctx.shape;
  check_traceable(shape->bounds_lower(), s.loc, s.type + ": its bounding box");
  check_traceable(shape->bounds_upper(), s.loc, s.type + ": its bounding box");
  shape->material = ctx.material;
  shape->alpha = alpha_test(ctx.alpha);
  if (const auto& e = ctx.emission) {
    auto light = located(s.loc, "", [&] {
      return std::make_unique<DiffuseAreaLight>(std::shared_ptr<const AnalyticShape>(shape), e->L,
                                                e->scale_for(shape->area()), e->twosided);
    });
    light->set_alpha(ctx.alpha);
    shape->emitter = light.get();
    ctx.scene.lights.push_back(std::move(light));
  }
  located(s.loc, "", [&] { ctx.scene.accel.add_analytic(std::move(shape)); });
}

LocatedFloat shape_float(const ShapeContext& ctx, const char* name, double fallback) {
  const io::Param* p = ctx.shape.params.find(name);
  return {ctx.shape.params.get_float(name, fallback), p ? p->loc : ctx.shape.loc};
}

double shape_phimax(const ShapeContext& ctx) {
  const LocatedFloat phimax = shape_float(ctx, "phimax", 360.0);
  if (!(phimax.value > 0.0))
    throw io::ParseError(phimax.loc, ctx.shape.type + ": 'phimax' must be positive, got " +
                                         format_number(phimax.value));
  double degrees = phimax.value;
  if (degrees > 360.0) {
    ctx.diag.note(phimax.loc, ctx.shape.type + ": 'phimax' above 360 clamped to 360");
    degrees = 360.0;
  }
  return degrees * (kPi / 180.0);
}

}  // namespace ruleta::render
