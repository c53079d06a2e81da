// Scene: everything an integrator may ask about — geometry (Embree), materials, lights and
// their power-proportional selection, the camera and the film settings. Built from a pbrt-v4
// description by render::build_scene (src/io/scene_builder.h) or by hand in tests.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/pbrt/diagnostics.h"
#include "render/accel.h"
#include "render/cameras/camera.h"
#include "render/filters/filter.h"
#include "render/light.h"
#include "render/lights/light_sampler.h"
#include "render/material.h"
#include "render/sensor.h"
#include "render/textures/camera_footprint.h"
#include "render/textures/texture_inputs.h"

namespace ruleta::render {

// What the scene file asks for; the command line may override each.
struct SceneSettings {
  int spp = 16;
  int maxdepth = 5;
  std::string integrator = "path";
  std::string outfile = "pbrt.exr";
};

struct Scene {
  Accel accel;
  std::unique_ptr<TextureInputs> textures;     // every texture the materials read (may be null)
  std::unique_ptr<CameraFootprint> footprint;  // what textures filter over (with a camera)
  std::vector<std::unique_ptr<Material>> materials;
  std::vector<std::unique_ptr<Light>> lights;
  std::vector<const Light*> infinite_lights;
  std::optional<LightSampler> light_sampler;  // power-proportional; built by finalize()
  std::optional<Camera> camera;
  io::SourceLocation camera_loc;  // its Camera directive, for errors found after the build
  Sensor sensor;                  // the film's exposure and white balance
  Filter filter = Filter::gaussian({1.5, 1.5}, 0.5);
  SceneSettings settings;
  // Some material has no BSDF (pbrt-v4's `interface`): set by finalize(); the integrators skip
  // such surfaces (integrators/interface_crossing.h) and need not look when it is false.
  bool has_interfaces = false;

  // After adding materials, geometry and lights: commits the accelerator, gives lights their
  // index and the scene bounds, builds the light sampler and sets has_interfaces.
  void finalize();

  std::optional<SurfaceInteraction> intersect(const Ray& ray) const { return accel.intersect(ray); }
  bool intersect(const Ray& ray, SurfaceInteraction& out) const {
    return accel.intersect(ray, out);
  }
  bool occluded(const Ray& ray) const { return accel.occluded(ray); }
};

}  // namespace ruleta::render
