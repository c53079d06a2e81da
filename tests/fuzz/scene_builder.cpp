// Fuzz target: parse, build (meshes, materials, lights into Embree) and render one sample per
// pixel at 4×4 with each integrator family in turn. Besides the parser's rule, a NaN or
// infinite sample from a scene the builder accepted is a defect.
#include "render/scene_builder.h"
#include "fuzz_support.h"
#include "io/pbrt/parser.h"
#include "render/film.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  const std::string text(fuzz::as_text(data, size));
  std::unique_ptr<render::Scene> scene;
  try {
    render::BuildOptions options;
    options.resolution = std::make_pair(4, 4);
    options.diag = [](const io::SourceLocation&, const std::string&) {};
    scene = render::build_scene(
        io::parse_pbrt_string(text, "fuzz.pbrt", "/nonexistent-fuzz-dir", options.diag), options);
  } catch (const io::ParseError&) {
    return 0;
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  static const char* const integrators[] = {"path", "bdpt", "lighttracer", "randomwalk"};
  render::IntegratorSettings settings;
  settings.maxdepth = std::min(scene->settings.maxdepth, 4);
  const char* name = integrators[size % 4];
  std::unique_ptr<render::Integrator> integrator;
  try {
    integrator = render::make_integrator(name, *scene, settings);
  } catch (const io::ParseError&) {
    return 0;  // a located refusal (light tracing with an orthographic camera)
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  try {
    render::Film film(scene->camera->width(), scene->camera->height(), scene->sensor);
    render::RenderOptions o;
    o.spp = 1;
    o.threads = 1;
    const render::RenderStats stats = render::render(*scene, *integrator, film, o);
    if (stats.nan_samples > 0) {
      std::fprintf(stderr, "defect: %llu NaN or infinite samples with %s\n",
                   static_cast<unsigned long long>(stats.nan_samples), name);
      std::abort();
    }
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  return 0;
}
