#include "render/scene_builder.h"

#include <algorithm>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "render/alpha.h"
#include "render/cameras/camera_factory.h"
#include "render/factory_support.h"
#include "render/filters/filter_factory.h"
#include "render/integrators/integrator.h"
#include "render/lights/light_factory.h"
#include "render/materials/diffuse.h"
#include "render/materials/material_factory.h"
#include "render/materials/normal_perturbation.h"
#include "render/shapes/shape_factory.h"
#include "render/textures/texture_factory.h"

namespace ruleta::render {

namespace {

// pbrt-v4's names for the kinds Ruleta has no registry for yet.
const std::vector<std::string> kPbrtFilms = {"rgb", "gbuffer", "spectral"};
const std::vector<std::string> kPbrtSamplers = {"halton", "independent", "paddedsobol", "pmj02bn",
                                                "sobol",  "stratified",  "zsobol"};
const std::vector<std::string> kPbrtAccelerators = {"bvh", "kdtree"};
const std::vector<std::string> kPbrtMedia = {"homogeneous", "uniformgrid", "rgbgrid", "cloud",
                                             "nanovdb"};
const std::vector<std::string> kPbrtOptions = {"disablepixeljitter",
                                               "disabletexturefiltering",
                                               "disablewavelengthjitter",
                                               "displacementedgescale",
                                               "forcediffuse",
                                               "msereferenceimage",
                                               "msereferenceout",
                                               "pixelstats",
                                               "rendercoordsys",
                                               "seed",
                                               "wavefront"};

bool listed(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// ParseError at `loc` unless `type` is one of pbrt-v4's names of that kind.
void check_pbrt_name(const std::vector<std::string>& names, const std::string& type,
                     const char* kind, const io::SourceLocation& loc) {
  if (listed(names, type)) return;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw io::ParseError(loc, std::string("unknown ") + kind + " type '" +
                                io::quote_for_message(type) + "'" + io::did_you_mean(type, names) +
                                "; pbrt-v4 has " + known);
}

class Builder {
 public:
  Builder(const io::SceneDescription& d, const BuildOptions& o) : d_(d), o_(o), diag_(o.diag) {}

  std::unique_ptr<Scene> build() {
    scene_ = std::make_unique<Scene>();
    film();
    sampler();
    integrator();
    filter();
    accelerator();
    options();
    camera();
    media();
    textures();
    materials();
    shapes();
    lights();
    scene_->finalize();
    return std::move(scene_);
  }

 private:
  void report_unused(const io::ParamSet& ps, const std::string& what) const {
    ps.report_unused(diag_.unsupported, what);
  }

  // The plugin `type` names; for a pbrt-v4 name that Ruleta lacks, the `stand_in` plugin
  // (nullptr: none, the directive is skipped) after the unsupported diagnostic `why`; a
  // ParseError for any other name.
  template <class Factory>
  const Plugin<Factory>* resolve(const PluginRegistry<Factory>& registry, const std::string& type,
                                 const io::SourceLocation& loc, const char* stand_in,
                                 const std::string& why) const {
    if (const auto* p = registry.find(type)) return p;
    if (!registry.is_pbrt_only(type)) throw io::ParseError(loc, registry.unknown(type));
    diag_.not_supported(loc, why);
    return stand_in ? registry.find(stand_in) : nullptr;
  }

  void film() {
    const io::Entity& f = d_.film;
    check_pbrt_name(kPbrtFilms, f.type, "film", f.loc);
    if (f.type != "rgb")
      diag_.not_supported(f.loc, "film '" + f.type + "' is rendered as an rgb film");
    width_ = f.params.get_int("xresolution", 1280);
    height_ = f.params.get_int("yresolution", 720);
    if (o_.resolution) std::tie(width_, height_) = *o_.resolution;
    if (width_ < 1 || height_ < 1 || width_ > 32768 || height_ > 32768)
      throw io::ParseError(f.loc, "film resolution must lie in [1, 32768]");
    scene_->settings.outfile = f.params.get_string("filename", "pbrt.exr");
    film_sensor(f);
    report_unused(f.params, "film");
  }

  // pbrt-v4's PixelSensor parameters (sensor.h); the exposure time comes from the camera.
  void film_sensor(const io::Entity& f) {
    iso_ = f.params.get_float("iso", 100.0);
    if (!(iso_ > 0.0 && iso_ <= 1e30))
      throw io::ParseError(f.params.find("iso")->loc, "iso must lie in (0, 1e30]");
    white_balance_ = f.params.get_float("whitebalance", 0.0);
    const io::Param* wb = f.params.find("whitebalance");
    if (!(white_balance_ >= 0.0 && white_balance_ <= 1e30))
      throw io::ParseError(wb->loc,
                           "whitebalance must be 0 (none) or a temperature in kelvin up to 1e30");
    const std::string sensor = f.params.get_string("sensor", "cie1931");
    if (sensor != "cie1931") {
      diag_.not_supported(f.params.find("sensor")->loc,
                          "sensor '" + sensor +
                              "' is rendered as the CIE 1931 observer ('cie1931'): no measured "
                              "camera responses");
      if (white_balance_ == 0.0) white_balance_ = 6500.0;  // pbrt-v4's default for a camera
    }
    if (white_balance_ > 0.0 && white_balance_ * 1.4388 / 1.4380 < 1667.0)
      diag_.not_supported(wb ? wb->loc : f.loc,
                          "whitebalance below 1666 K is rendered with the white of a 1667 K "
                          "blackbody (the range of the Planckian-locus formula, sensor.h)");
  }

  // Ruleta's camera samples are independent uniform numbers (pixel_sampler.h): every other
  // pbrt-v4 sampler is read for its sample count only.
  void sampler() {
    const io::Entity& s = d_.sampler;
    check_pbrt_name(kPbrtSamplers, s.type, "sampler", s.loc);
    int& spp = scene_->settings.spp;
    if (s.type == "stratified") {
      spp = s.params.get_int("xsamples", 4) * s.params.get_int("ysamples", 4);
      s.params.get_bool("jitter", true);
    } else {
      spp = s.params.get_int("pixelsamples", 16);
    }
    if (spp < 1) throw io::ParseError(s.loc, "pixelsamples must be positive");
    // A note, not an unsupported feature: every pbrt-v4 sampler gives an unbiased estimate of the
    // same image; only the noise differs.
    if (s.specified() && s.type != "independent")
      diag_.note(s.loc, "sampler '" + s.type + "' is rendered with independent uniform samples");
    report_unused(s.params, "sampler");
  }

  void integrator() {
    const io::Entity& i = d_.integrator;
    auto& s = scene_->settings;
    s.maxdepth = i.params.get_int("maxdepth", 5);
    if (s.maxdepth < 0) throw io::ParseError(i.loc, "maxdepth must be non-negative");
    const auto& registry = integrator_registry();
    if (registry.find(i.type) || !i.specified()) {
      s.integrator = registry.find(i.type) ? i.type : "path";  // pbrt-v4's default is volpath
    } else {
      s.integrator = resolve(registry, i.type, i.loc, "path",
                             "integrator '" + i.type + "' is rendered with 'path'")
                         ->name;
    }
    report_unused(i.params, "integrator '" + i.type + "'");
  }

  void filter() {
    const io::Entity& f = d_.filter;
    const auto* plugin = resolve(filter_registry(), f.type, f.loc, "gaussian",
                                 "filter '" + f.type + "' is rendered as a gaussian filter");
    const FilterContext ctx{f.params, f.loc, diag_};
    scene_->filter =
        located(f.loc, "filter '" + f.type + "': ", [&] { return plugin->create(ctx); });
    report_unused(f.params, "filter");
  }

  // Embree builds the acceleration structure; pbrt-v4's accelerator parameters change its
  // speed, not the image, and are not reported.
  void accelerator() {
    const io::Entity& a = d_.accelerator;
    check_pbrt_name(kPbrtAccelerators, a.type, "accelerator", a.loc);
    for (const auto& p : a.params.params()) a.params.find(p.name);
  }

  void options() {
    for (const io::OptionDescription& o : d_.options) {
      if (!listed(kPbrtOptions, o.name))
        throw io::ParseError(o.loc, "unknown option '" + io::quote_for_message(o.name) + "'" +
                                        io::did_you_mean(o.name, kPbrtOptions));
      diag_.not_supported(o.loc, "Option '" + o.name + "' is not supported (ignored)");
    }
  }

  void camera() {
    const io::CameraDescription& c = d_.camera;
    const auto* plugin = resolve(camera_registry(), c.type, c.loc, "perspective",
                                 "camera '" + c.type + "' is rendered as a perspective camera");
    const Transform world_from_camera = affine(c.world_from_camera, c.loc, "camera");
    const CameraContext ctx{c.params, c.loc, world_from_camera, width_, height_, diag_};
    scene_->camera.emplace(located(c.loc, "camera: ", [&] { return plugin->create(ctx); }));
    scene_->camera_loc = c.loc;
    report_unused(c.params, "camera");
    // pbrt-v4's imaging ratio of the rgb film: exposure time · ISO / 100.
    const double ratio = scene_->camera->exposure_time() * iso_ / 100.0;
    if (!(ratio >= 1e-30 && ratio <= 1e30))
      throw io::ParseError(d_.film.loc, "the imaging ratio exposure time · iso / 100 = " +
                                            format_number(ratio) + " must lie in [1e-30, 1e30]");
    scene_->sensor = Sensor(ratio, white_balance_);
  }

  // Media are parsed but not rendered: their type names are checked, and each use of a medium
  // is reported unsupported where it is used.
  void media() {
    for (const io::MediumDescription& m : d_.media) {
      const std::string type = m.params.get_string("type", "");
      if (type.empty())
        throw io::ParseError(
            m.loc, "medium '" + io::quote_for_message(m.name) + "' has no \"string type\"");
      check_pbrt_name(kPbrtMedia, type, "medium", m.loc);
    }
  }

  // Textures in file order, so each may use the ones named before it.
  void textures() {
    scene_->textures = std::make_unique<TextureInputs>(diag_);
    TextureInputs& inputs = *scene_->textures;
    if (scene_->camera) {
      scene_->footprint = std::make_unique<CameraFootprint>(*scene_->camera, scene_->settings.spp);
      inputs.footprint = scene_->footprint.get();
    }
    for (const io::TextureDescription& t : d_.textures) {
      const std::string what = "texture '" + io::quote_for_message(t.name) + "'";
      const auto* plugin = resolve(
          texture_registry(), t.type, t.loc, nullptr,
          what + ": texture type '" + t.type + "' is not supported; materials use their defaults");
      const auto inverse = t.object_to_world.inverse();
      if (!inverse) throw io::ParseError(t.loc, what + ": its transform is singular");
      const Transform texture_from_world = affine(*inverse, t.loc, "texture");
      const TextureContext ctx{t.params, t.loc, what, diag_, inputs, texture_from_world, images_};
      if (t.value_type == "float") {
        if (!plugin || !plugin->create.make_float) {
          if (plugin) throw io::ParseError(t.loc, what + ": '" + t.type + "' has no float kind");
          inputs.add_named(t.name, std::make_unique<ConstantFloatTexture>(1.0), t.loc);
          continue;
        }
        inputs.add_named(
            t.name, located(t.loc, what + ": ", [&] { return plugin->create.make_float(ctx); }),
            t.loc);
      } else {
        if (!plugin || !plugin->create.make_spectrum) {
          if (plugin) throw io::ParseError(t.loc, what + ": '" + t.type + "' has no spectrum kind");
          inputs.add_named(t.name, std::make_unique<ConstantSpectrumTexture>(Rgb(0.5)), t.loc);
          continue;
        }
        inputs.add_named(
            t.name, located(t.loc, what + ": ", [&] { return plugin->create.make_spectrum(ctx); }),
            t.loc);
      }
      report_unused(t.params, what);
    }
  }

  std::unique_ptr<Material> material(const io::MaterialDescription& m) {
    const std::string what = "material '" + (m.name.empty() ? m.type : m.name) + "'";
    const auto* plugin = resolve(
        material_registry(), m.type.empty() ? std::string("diffuse") : m.type, m.loc, nullptr,
        what + ": material type '" + m.type + "' is not supported; using a diffuse stand-in");
    if (!plugin)
      return std::make_unique<DiffuseMaterial>(Rgb(0.5));  // its parameters are not ours to judge
    const MaterialContext ctx{m.params,
                              m.loc,
                              what,
                              diag_,
                              *scene_->textures,
                              [&](const std::string& name) -> const Material* {
                                const auto it = named_materials_.find(name);
                                return it == named_materials_.end() ? nullptr : it->second;
                              },
                              [&] {
                                std::vector<std::string> names;
                                for (const auto& [n, mat] : named_materials_) names.push_back(n);
                                return names;
                              }};
    auto out = located(m.loc, what + ": ", [&] { return plugin->create(ctx); });
    // Parameters every pbrt-v4 material but `mix` takes (a mix shades with the chosen one's).
    if (m.type != "mix") out->set_perturbation(normal_perturbation_input(ctx, normal_maps_));
    report_unused(m.params, what);
    return out;
  }

  void materials() {
    for (const io::MaterialDescription& m : d_.materials) {
      scene_->materials.push_back(material(m));
      if (!m.name.empty()) named_materials_[m.name] = scene_->materials.back().get();
    }
  }

  void shapes() {
    for (const io::ShapeDescription& s : d_.shapes) shape(s, -1, diag_);
    instances();
  }

  // The placement of a shape that an instance puts into the world: its alpha is read in
  // object space (render/alpha.h, ObjectSpaceAlpha).
  struct InstancePlacement {
    Transform world_from_object, object_from_world;
  };

  // One shape, into the world (object −1) or into Accel object `object` (in object space);
  // `placement` when an instance puts the shape of an object into the world.
  void shape(const io::ShapeDescription& s, int object, const io::Diagnostics& diag,
             const InstancePlacement* placement = nullptr) {
    const auto* plugin = resolve(shape_registry(), s.type, s.loc, nullptr,
                                 "shape '" + s.type + "' is not supported; skipped");
    if (!plugin) return;
    const Material* material = scene_->materials.at(std::size_t(s.material)).get();
    std::optional<AreaEmission> emits = emission(s);
    if (emits && !material->has_bsdf()) {
      // pbrt-v4 ignores it too ("Ignoring area light specification for shape with
      // interface material", scene.cpp): integrators/interface_crossing.h.
      diag.note(s.loc, "shape '" + s.type + "': an area light on an 'interface' surface " +
                           "emits nothing (as in pbrt-v4)");
      emits.reset();
    }
    const FloatTexture* cut_out = alpha(s);
    if (cut_out && placement && !cut_out->constant())
      cut_out = scene_->textures->keep(std::make_unique<ObjectSpaceAlpha>(
          cut_out, placement->world_from_object, placement->object_from_world));
    const ShapeContext ctx{s, material, emits, diag, *scene_, cut_out, object};
    plugin->create(ctx);
    s.params.report_unused(diag.unsupported, "shape '" + s.type + "'");
  }

  // Objects and their instances (accel.h, "Instancing"): an object's triangle meshes are built
  // once, in object space, into an Accel object that every instance places by its transform;
  // its other shapes (spheres, disks, cylinders, bilinear meshes: Accel intersects them in world
  // space) are built per instance at world_from_instance · object_to_world, reported at the
  // first instance only, their alpha read in object space (render/alpha.h).
  void instances() {
    std::vector<int> built(d_.objects.size(), -1);
    const io::Diagnostics silent;
    for (const io::InstanceDescription& in : d_.instances) {
      const io::ObjectDescription& object = d_.objects.at(std::size_t(in.object));
      const auto inverse = in.world_from_instance.inverse();
      if (!inverse) throw io::ParseError(in.loc, "ObjectInstance: its transform is singular");
      const InstancePlacement placement{affine(in.world_from_instance, in.loc, "ObjectInstance"),
                                        affine(*inverse, in.loc, "ObjectInstance")};
      int& id = built[std::size_t(in.object)];
      const bool first = id < 0;
      if (first) {
        id = scene_->accel.add_object();
        for (const io::ShapeDescription& s : object.shapes)
          if (instanced_in_object_space(s.type)) shape(s, id, diag_);
      }
      for (const io::ShapeDescription& s : object.shapes) {
        if (instanced_in_object_space(s.type) || (!first && !shape_registry().find(s.type)))
          continue;
        io::ShapeDescription placed = s;
        placed.object_to_world = in.world_from_instance * s.object_to_world;
        shape(placed, -1, first ? diag_ : silent, &placement);
      }
      scene_->accel.add_instance(id, placement.world_from_object, placement.object_from_world);
    }
  }

  static bool instanced_in_object_space(const std::string& type) {
    return type == "trianglemesh" || type == "plymesh" || type == "loopsubdiv";
  }

  // "alpha", which every pbrt-v4 shape takes: a float or a named float texture (pbrt-v4's
  // getAlphaTexture; an unknown name or a spectrum texture is a located error); nullptr when the
  // shape is opaque (absent, or a constant ≥ 1).
  const FloatTexture* alpha(const io::ShapeDescription& s) const {
    return alpha_test(scene_->textures->scalar(s.params, "alpha", "shape '" + s.type + "'"));
  }

  std::optional<AreaEmission> emission(const io::ShapeDescription& s) {
    if (s.area_light < 0) return std::nullopt;
    const io::AreaLightDescription& a = d_.area_lights.at(std::size_t(s.area_light));
    const AreaEmission e = area_emission_params(a, diag_);
    if (!reported_area_lights_.contains(s.area_light)) {
      report_unused(a.params, "area light");
      reported_area_lights_.insert({s.area_light, true});
    }
    return e;
  }

  void lights() {
    for (const io::LightDescription& l : d_.lights) {
      const auto* plugin = resolve(light_registry(), l.type, l.loc, nullptr,
                                   "light '" + l.type + "' is not supported; skipped");
      if (!plugin) continue;
      const Transform light_to_world = affine(l.light_to_world, l.loc, "light");
      const LightContext ctx{l.params, l.loc, light_to_world, diag_};
      scene_->lights.push_back(located(l.loc, "", [&] { return plugin->create(ctx); }));
      report_unused(l.params, "light '" + l.type + "'");
    }
  }

  const io::SceneDescription& d_;
  const BuildOptions& o_;
  const io::Diagnostics& diag_;
  std::unique_ptr<Scene> scene_;
  int width_ = 1280, height_ = 720;
  double iso_ = 100.0, white_balance_ = 0.0;
  std::map<int, bool> reported_area_lights_;
  ImageCache images_;
  NormalMapImages normal_maps_;  // read once, shared by every material naming one
  std::map<std::string, const Material*> named_materials_;
};

}  // namespace

std::unique_ptr<Scene> build_scene(const io::SceneDescription& description,
                                   const BuildOptions& options) {
  return Builder(description, options).build();
}

}  // namespace ruleta::render
