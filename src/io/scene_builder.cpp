#include "io/scene_builder.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "io/image.h"
#include "io/pbrt/shape_mesh.h"
#include "render/lights/diffuse_area.h"
#include "render/lights/distant.h"
#include "render/lights/infinite.h"
#include "render/lights/point.h"
#include "render/materials/material.h"

namespace ruleta::io {

using render::Rgb;
using render::Vec3;

namespace {

Vec3 vec(const Double3& a) { return {a[0], a[1], a[2]}; }

// Embree traces a ray only if every component of its origin and direction is at most 1.844e18
// (its FLT_LARGE) in magnitude, and asserts otherwise. Rays start at surface, camera and light
// points, and a shadow ray's direction spans up to the scene's diameter, so world positions are
// limited to 1e15 in each coordinate: far beyond any real scene, and a clear error here instead
// of an abort mid-render (a vertex at 1e30 did that).
constexpr double kMaxCoordinate = 1e15;

bool traceable(Vec3 p) {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate && std::abs(p.z) <= kMaxCoordinate;
}

ParseError untraceable(Vec3 p, const SourceLocation& loc, const std::string& what) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " lies at (%g, %g, %g) in world space, outside the range rays can be traced in "
                "(|x|, |y|, |z| <= %g)", p.x, p.y, p.z, kMaxCoordinate);
  return ParseError(loc, what + buf);
}

void check_traceable(Vec3 p, const SourceLocation& loc, const std::string& what) {
  if (!traceable(p)) throw untraceable(p, loc, what);
}

// Runs fn: a std::invalid_argument from a lower layer's own check (a BSDF's roughness, a light's
// triangle, a filter's radius, Embree's buffers) becomes a ParseError at `loc`, prefixed by
// `what`; a ParseError, already located, passes as it is.
template <class Fn>
decltype(auto) located(const SourceLocation& loc, const std::string& what, Fn&& fn) {
  try {
    return fn();
  } catch (const ParseError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw ParseError(loc, what + e.what());
  }
}

// Indices of refraction η and extinction coefficients k: real materials stay below ~30, and
// above 1e4 the Fresnel terms ((η² + k²)², …) lose their precision and then overflow (η or
// k = 1e308 gave NaN samples); larger values are an error, not a mirror.
constexpr double kMaxOpticalConstant = 1e4;

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

render::Transform affine(const Matrix4& m, const SourceLocation& loc, const char* what) {
  if (std::abs(m.m[3][0]) + std::abs(m.m[3][1]) + std::abs(m.m[3][2]) > 1e-9 || std::abs(m.m[3][3] - 1.0) > 1e-9)
    throw ParseError(loc, std::string(what) + ": projective transforms are not supported");
  render::Transform t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) t.m[i][j] = m.m[i][j];
  return t;
}

// RGB values of the named spectra pbrt-v4 scenes use most (linear sRGB approximations of the
// measured data): conductors' η and k, and glasses' index at 550 nm.
struct NamedConductor {
  Rgb eta, k;
};
const std::map<std::string, NamedConductor>& named_conductors() {
  static const std::map<std::string, NamedConductor> m = {
      {"metal-Cu", {{0.200438, 0.924033, 1.102212}, {3.912949, 2.452848, 2.142188}}},
      {"metal-Au", {{0.143119, 0.374957, 1.442479}, {3.983160, 2.385721, 1.603215}}},
      {"metal-Ag", {{0.155265, 0.116723, 0.138342}, {4.828350, 3.122249, 2.146961}}},
      {"metal-Al", {{1.657460, 0.880369, 0.521229}, {9.223869, 6.269523, 4.837001}}},
  };
  return m;
}
const std::map<std::string, double>& named_glasses() {
  static const std::map<std::string, double> m = {
      {"glass-BK7", 1.5168}, {"glass-BAF10", 1.67}, {"glass-FK51A", 1.4866}, {"glass-LASF9", 1.85},
      {"glass-F5", 1.6034},  {"glass-F10", 1.6200}, {"glass-F11", 1.6209},  {"fused-silica", 1.4585},
  };
  return m;
}

class Builder {
 public:
  Builder(const SceneDescription& d, const BuildOptions& o) : d_(d), o_(o) {}

  std::unique_ptr<render::Scene> build() {
    scene_ = std::make_unique<render::Scene>();
    settings();
    camera();
    materials();
    shapes();
    lights();
    scene_->finalize();
    return std::move(scene_);
  }

 private:
  void warn(const SourceLocation& loc, const std::string& msg) const {
    if (o_.warn) o_.warn(loc, msg);
  }

  // An RGB (or a grey float, or a named spectrum) parameter; nullopt when absent.
  std::optional<Rgb> color(const ParamSet& ps, const char* name, const std::string& what) const {
    const Param* p = ps.find_single(name);
    if (!p) return std::nullopt;
    const auto& v = *p->values;
    auto non_negative = [&](Rgb c) {
      for (double x : {c.r, c.g, c.b})
        if (x < 0.0) throw ParseError(p->loc, what + ": '" + std::string(name) + "' must not be negative, got " + format_number(x));
      return c;
    };
    switch (p->type) {
      case ParamType::Rgb: return non_negative(Rgb{v.numbers[0], v.numbers[1], v.numbers[2]});
      case ParamType::Float: return non_negative(Rgb(v.numbers[0]));
      case ParamType::Blackbody:
        warn(p->loc, what + ": blackbody spectra are rendered as white of the same luminance (RGB renderer)");
        return Rgb(1.0);
      case ParamType::Spectrum:
        if (!v.strings.empty()) warn(p->loc, what + ": named spectrum '" + v.strings[0] + "' has no RGB value here; using grey 1");
        else warn(p->loc, what + ": sampled spectra are not supported; using grey 1");
        return Rgb(1.0);
      case ParamType::Texture:
        warn(p->loc, what + ": textures are not supported; '" + std::string(name) + "' uses its default");
        return std::nullopt;
      default: throw ParseError(p->loc, what + ": '" + std::string(name) + "' must be rgb, float or spectrum");
    }
  }

  // A reflectance above 1 is clamped, as pbrt-v4's materials do (diffuse to 1, conductor to 0.9999).
  std::optional<Rgb> reflectance(const ParamSet& ps, const std::string& what, double most) const {
    auto r = color(ps, "reflectance", what);
    if (r && (r->r > most || r->g > most || r->b > most)) {
      warn(ps.find("reflectance")->loc, what + ": reflectance above " + format_number(most) + " clamped to it");
      *r = Rgb{std::min(r->r, most), std::min(r->g, most), std::min(r->b, most)};
    }
    return r;
  }

  void settings() {
    auto& s = scene_->settings;
    const ParamSet& film = d_.film.params;
    if (d_.film.type != "rgb" && d_.film.specified())
      warn(d_.film.loc, "film '" + d_.film.type + "' is rendered as an rgb film");
    width_ = film.get_int("xresolution", 1280);
    height_ = film.get_int("yresolution", 720);
    if (o_.resolution) std::tie(width_, height_) = *o_.resolution;
    if (width_ < 1 || height_ < 1 || width_ > 32768 || height_ > 32768)
      throw ParseError(d_.film.loc, "film resolution must lie in [1, 32768]");
    s.outfile = film.get_string("filename", "pbrt.exr");
    film.report_unused(o_.warn, "film");

    s.spp = d_.sampler.params.get_int("pixelsamples", 16);
    if (s.spp < 1) throw ParseError(d_.sampler.loc, "pixelsamples must be positive");
    d_.sampler.params.report_unused(o_.warn, "sampler");

    const std::string& it = d_.integrator.type;
    s.maxdepth = d_.integrator.params.get_int("maxdepth", 5);
    if (s.maxdepth < 0) throw ParseError(d_.integrator.loc, "maxdepth must be non-negative");
    if (it == "path" || it == "randomwalk" || it == "bdpt" || it == "lighttracer") {
      s.integrator = it;
    } else {
      s.integrator = "path";
      if (d_.integrator.specified()) warn(d_.integrator.loc, "integrator '" + it + "' is rendered with 'path'");
    }
    d_.integrator.params.report_unused(o_.warn, "integrator");

    const ParamSet& f = d_.filter.params;
    const std::string& ft = d_.filter.type;
    located(d_.filter.loc, "filter '" + ft + "': ", [&] { filter(f, ft); });
    f.report_unused(o_.warn, "filter");
  }

  void filter(const ParamSet& f, const std::string& ft) {
    if (ft == "box") {
      scene_->filter = render::Filter::box({f.get_float("xradius", 0.5), f.get_float("yradius", 0.5)});
    } else if (ft == "triangle") {
      scene_->filter = render::Filter::triangle({f.get_float("xradius", 2.0), f.get_float("yradius", 2.0)});
    } else {
      if (ft != "gaussian") warn(d_.filter.loc, "filter '" + ft + "' is rendered as a gaussian filter");
      scene_->filter = render::Filter::gaussian({f.get_float("xradius", 1.5), f.get_float("yradius", 1.5)},
                                                f.get_float("sigma", 0.5));
    }
  }

  void camera() {
    const CameraDescription& c = d_.camera;
    if (c.type != "perspective") warn(c.loc, "camera '" + c.type + "' is rendered as a perspective camera");
    const double fov = c.params.get_float("fov", 90.0);
    if (!(fov > 0.0 && fov < 180.0)) throw ParseError(c.loc, "fov must lie in (0, 180)");
    if (c.params.get_float("lensradius", 0.0) > 0.0) warn(c.loc, "depth of field (lensradius) is not supported");
    c.params.report_unused(o_.warn, "camera");
    const render::Transform world_from_camera = affine(c.world_from_camera, c.loc, "camera");
    check_traceable(world_from_camera.point({0, 0, 0}), c.loc, "camera: its position");
    scene_->camera.emplace(world_from_camera, width_, height_, fov);
  }

  double alpha(const ParamSet& ps, const char* name, double fallback_roughness, bool remap) const {
    return render::roughness_to_alpha(ps.get_float(name, fallback_roughness), remap);
  }

  std::unique_ptr<render::Material> material(const MaterialDescription& m) {
    const std::string what = "material '" + (m.name.empty() ? m.type : m.name) + "'";
    const ParamSet& ps = m.params;
    std::unique_ptr<render::Material> out;
    const bool remap = ps.get_bool("remaproughness", true);
    const double rough = ps.get_float("roughness", 0.0);
    if (m.type == "diffuse" || m.type.empty()) {
      out = std::make_unique<render::DiffuseMaterial>(reflectance(ps, what, 1.0).value_or(Rgb(0.5)));
    } else if (m.type == "conductor") {
      const double ax = alpha(ps, "uroughness", rough, remap), ay = alpha(ps, "vroughness", rough, remap);
      if (auto r = reflectance(ps, what, 0.9999)) {
        out = std::make_unique<render::ConductorMaterial>(render::ConductorMaterial::from_reflectance(*r, ax, ay));
      } else {
        Rgb eta = render::ConductorMaterial::kCopperEta, k = render::ConductorMaterial::kCopperK;
        named_or_rgb(ps, "eta", what, eta, true);
        named_or_rgb(ps, "k", what, k, false);
        out = std::make_unique<render::ConductorMaterial>(eta, k, ax, ay);
      }
    } else if (m.type == "dielectric" || m.type == "thindielectric") {
      if (m.type == "thindielectric") warn(m.loc, what + ": thindielectric is rendered as a dielectric");
      double eta = 1.5;
      if (const Param* p = ps.find_single("eta")) {
        if (p->type == ParamType::Float) eta = p->values->numbers[0];
        else if (p->type == ParamType::Spectrum && !p->values->strings.empty()) {
          const auto g = named_glasses().find(p->values->strings[0]);
          if (g != named_glasses().end()) eta = g->second;
          else warn(p->loc, what + ": unknown glass '" + p->values->strings[0] + "'; using eta 1.5");
        } else {
          warn(p->loc, what + ": eta must be a float or a named spectrum; using 1.5");
        }
      }
      if (!(eta > 0.0 && eta <= kMaxOpticalConstant))
        throw ParseError(m.loc, what + ": eta must lie in (0, " + format_number(kMaxOpticalConstant) + "], got " + format_number(eta));
      out = std::make_unique<render::DielectricMaterial>(eta, alpha(ps, "uroughness", rough, remap),
                                                         alpha(ps, "vroughness", rough, remap));
    } else {
      warn(m.loc, what + ": material type '" + m.type + "' is not supported; using a diffuse stand-in");
      out = std::make_unique<render::DiffuseMaterial>(Rgb(0.5));
      return out;  // its parameters are not ours to judge
    }
    ps.get_texture("displacement");
    ps.get_string("normalmap", "");
    ps.report_unused(o_.warn, what);
    return out;
  }

  // Conductor η/k: rgb, or a named spectrum "metal-X-eta" / "metal-X-k".
  void named_or_rgb(const ParamSet& ps, const char* name, const std::string& what, Rgb& value, bool is_eta) const {
    const Param* p = ps.find_single(name);
    if (!p) return;
    if (p->type == ParamType::Spectrum && !p->values->strings.empty()) {
      std::string s = p->values->strings[0];
      const std::string suffix = is_eta ? "-eta" : "-k";
      if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const auto c = named_conductors().find(s.substr(0, s.size() - suffix.size()));
        if (c != named_conductors().end()) {
          value = is_eta ? c->second.eta : c->second.k;
          return;
        }
      }
      warn(p->loc, what + ": unknown spectrum '" + s + "'; using copper");
      return;
    }
    if (p->type == ParamType::Rgb) value = {p->values->numbers[0], p->values->numbers[1], p->values->numbers[2]};
    else if (p->type == ParamType::Float) value = Rgb(p->values->numbers[0]);
    else warn(p->loc, what + ": '" + std::string(name) + "' must be rgb or a named spectrum; using copper");
    for (double c : {value.r, value.g, value.b})
      if (!((is_eta ? c > 0.0 : c >= 0.0) && c <= kMaxOpticalConstant))
        throw ParseError(p->loc, what + ": '" + std::string(name) + "' must lie in " + (is_eta ? "(0, " : "[0, ") +
                                     format_number(kMaxOpticalConstant) + "], got " + format_number(c));
  }

  void materials() {
    for (const MaterialDescription& m : d_.materials)
      scene_->materials.push_back(located(m.loc, "material '" + m.type + "': ", [&] { return material(m); }));
  }

  // The area light parameters of a shape, or nullopt.
  struct Emission {
    Rgb L;
    double scale;
    bool twosided;
  };
  std::optional<Emission> emission(const ShapeDescription& s) {
    if (s.area_light < 0) return std::nullopt;
    const AreaLightDescription& a = d_.area_lights.at(std::size_t(s.area_light));
    if (a.type != "diffuse") {
      warn(a.loc, "area light '" + a.type + "' is not supported");
      return std::nullopt;
    }
    Emission e{color(a.params, "L", "area light").value_or(Rgb(1.0)), a.params.get_float("scale", 1.0),
               a.params.get_bool("twosided", false)};
    if (a.params.has("filename")) warn(a.loc, "area light: image-textured emission is not supported");
    if (!reported_area_lights_.contains(s.area_light)) {
      a.params.report_unused(o_.warn, "area light");
      reported_area_lights_.insert({s.area_light, true});
    }
    if (e.L.r < 0 || e.L.g < 0 || e.L.b < 0 || !(e.scale >= 0)) throw ParseError(a.loc, "area light: L and scale must be non-negative");
    return e;
  }

  void shapes() {
    for (const ShapeDescription& s : d_.shapes) {
      const render::Material* mat = scene_->materials.at(std::size_t(s.material)).get();
      if (is_mesh_shape(s.type)) {
        mesh(s, mat);
      } else if (s.type == "sphere") {
        sphere(s, mat);
      } else {
        warn(s.loc, "shape '" + s.type + "' is not supported; skipped");
      }
    }
  }

  void mesh(const ShapeDescription& s, const render::Material* mat) {
    TriangleMesh m = shape_triangle_mesh(s, o_.warn);
    const render::Transform t = affine(s.object_to_world, s.loc, "shape");
    const auto inv = s.object_to_world.inverse();
    if (!inv) throw ParseError(s.loc, "shape: singular transform");
    const render::Transform ti = affine(*inv, s.loc, "shape");
    render::TriangleMeshShape shape;
    shape.positions.reserve(m.positions.size() * 3);
    for (const auto& p : m.positions) {
      const Vec3 w = t.point({p[0], p[1], p[2]});
      if (!traceable(w)) throw untraceable(w, s.loc, "shape '" + s.type + "': a vertex");
      shape.positions.insert(shape.positions.end(), {float(w.x), float(w.y), float(w.z)});
    }
    for (const auto& n : m.normals) {
      const Vec3 w = normalize(ti.transpose_vector({n[0], n[1], n[2]}));
      shape.normals.insert(shape.normals.end(), {float(w.x), float(w.y), float(w.z)});
    }
    for (const auto& uv : m.uvs) shape.uvs.insert(shape.uvs.end(), {uv[0], uv[1]});
    shape.indices = std::move(m.indices);
    shape.material = mat;
    shape.flip_normals = s.reverse_orientation != s.object_to_world.swaps_handedness();
    s.params.get_texture("alpha");
    s.params.report_unused(o_.warn, "shape '" + s.type + "'");
    if (const auto e = emission(s)) {
      // A zero-area triangle emits nothing (real meshes have some): no light for it, one warning.
      shape.emitters.assign(shape.triangle_count(), nullptr);
      std::size_t degenerate = 0;
      for (std::size_t i = 0; i < shape.triangle_count(); ++i) {
        const render::Triangle tri = render::triangle(shape, i);
        if (!(tri.area() > 0.0 && std::isfinite(tri.area()))) {
          ++degenerate;
          continue;
        }
        auto light = located(s.loc, "", [&] { return std::make_unique<render::DiffuseAreaLight>(tri, e->L, e->scale, e->twosided); });
        shape.emitters[i] = light.get();
        scene_->lights.push_back(std::move(light));
      }
      if (degenerate > 0)
        warn(s.loc, "shape '" + s.type + "': " + std::to_string(degenerate) + " of " +
                        std::to_string(shape.triangle_count()) + " emitting triangles have no area and emit nothing");
    }
    located(s.loc, "", [&] { scene_->accel.add_mesh(std::move(shape)); });
  }

  void sphere(const ShapeDescription& s, const render::Material* mat) {
    const double radius = s.params.get_float("radius", 1.0);
    if (!(radius > 0.0)) throw ParseError(s.loc, "sphere: radius must be positive");
    if (s.params.get_float("zmin", -radius) > -radius || s.params.get_float("zmax", radius) < radius ||
        s.params.get_float("phimax", 360.0) < 360.0)
      warn(s.loc, "partial spheres (zmin, zmax, phimax) are rendered whole");
    s.params.report_unused(o_.warn, "shape 'sphere'");
    const render::Transform t = affine(s.object_to_world, s.loc, "shape");
    // A similarity transform keeps a sphere a sphere: the scale is the length of any column.
    const Vec3 cx = t.vector({1, 0, 0}), cy = t.vector({0, 1, 0}), cz = t.vector({0, 0, 1});
    const double sx = length(cx), sy = length(cy), sz = length(cz);
    if (std::abs(sx - sy) > 1e-6 * sx || std::abs(sx - sz) > 1e-6 * sx || std::abs(dot(cx, cy)) > 1e-6 * sx * sy)
      warn(s.loc, "sphere under a non-uniform scale is rendered as a sphere");
    render::SphereShape shape;
    shape.center = t.point({0, 0, 0});
    shape.radius = radius * sx;
    check_traceable(shape.center + Vec3{shape.radius, shape.radius, shape.radius}, s.loc, "sphere: its bounding box");
    check_traceable(shape.center - Vec3{shape.radius, shape.radius, shape.radius}, s.loc, "sphere: its bounding box");
    shape.material = mat;
    shape.reverse_orientation = s.reverse_orientation != s.object_to_world.swaps_handedness();
    if (const auto e = emission(s)) {
      auto light = located(s.loc, "", [&] { return std::make_unique<render::DiffuseAreaLight>(shape, e->L, e->scale, e->twosided); });
      shape.emitter = light.get();
      scene_->lights.push_back(std::move(light));
    }
    located(s.loc, "", [&] { scene_->accel.add_sphere(shape); });
  }

  void lights() {
    for (const LightDescription& l : d_.lights) {
      const ParamSet& ps = l.params;
      const render::Transform t = affine(l.light_to_world, l.loc, "light");
      const double scale = ps.get_float("scale", 1.0);
      if (ps.has("power")) warn(l.loc, "light: 'power' normalisation is not supported; using scale");
      ps.get_float("power", 0.0);
      std::unique_ptr<render::Light> light;
      try {
        if (l.type == "point") {
          const Vec3 from = vec(ps.get_point3("from", {0, 0, 0}));
          check_traceable(t.point(from), l.loc, "point light: its position");
          light = std::make_unique<render::PointLight>(t.point(from), color(ps, "I", "point light").value_or(Rgb(1.0)), scale);
        } else if (l.type == "distant") {
          const Vec3 from = vec(ps.get_point3("from", {0, 0, 0})), to = vec(ps.get_point3("to", {0, 0, 1}));
          light = std::make_unique<render::DistantLight>(normalize(t.vector(from - to)),
                                                         color(ps, "L", "distant light").value_or(Rgb(1.0)), scale);
        } else if (l.type == "infinite") {
          const render::Frame frame{normalize(t.vector({1, 0, 0})), normalize(t.vector({0, 1, 0})), normalize(t.vector({0, 0, 1}))};
          const std::string file = ps.get_filename("filename");
          if (!file.empty()) {
            try {
              light = render::InfiniteLight::from_file(file, scale, frame);
            } catch (const ImageError& e) {
              throw ParseError(l.loc, e.what());
            }
          } else {
            light = std::make_unique<render::InfiniteLight>(color(ps, "L", "infinite light").value_or(Rgb(1.0)), scale, frame);
          }
        } else {
          warn(l.loc, "light '" + l.type + "' is not supported; skipped");
          continue;
        }
      } catch (const ParseError&) {
        throw;  // already located (a parameter's own position)
      } catch (const std::invalid_argument& e) {
        throw ParseError(l.loc, e.what());
      }
      ps.report_unused(o_.warn, "light '" + l.type + "'");
      scene_->lights.push_back(std::move(light));
    }
  }

  const SceneDescription& d_;
  const BuildOptions& o_;
  std::unique_ptr<render::Scene> scene_;
  int width_ = 1280, height_ = 720;
  std::map<int, bool> reported_area_lights_;
};

}  // namespace

std::unique_ptr<render::Scene> build_scene(const SceneDescription& description, const BuildOptions& options) {
  return Builder(description, options).build();
}

}  // namespace ruleta::io
