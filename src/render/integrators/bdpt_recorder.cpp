#include "render/integrators/bdpt_recorder.h"

namespace ruleta::render {

void StrategyImages::record(const StrategyRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  Images& im = images_[{r.s, r.t}];
  if (!im.weighted) {
    im.weighted = std::make_unique<Film>(width_, height_, sensor_);
    im.unweighted = std::make_unique<Film>(width_, height_, sensor_);
  }
  if (!r.unweighted.is_finite()) return;
  if (r.splat) {
    im.weighted->add_splat(r.raster, r.unweighted * r.weight, filter_, 0, height_);
    im.unweighted->add_splat(r.raster, r.unweighted, filter_, 0, height_);
  } else {
    im.weighted->add_splat(r.sample.x, r.sample.y, r.unweighted * r.weight);
    im.unweighted->add_splat(r.sample.x, r.sample.y, r.unweighted);
  }
}

std::map<std::pair<int, int>, StrategyImages::Images>& StrategyImages::images(
    double paths_per_pixel) {
  for (auto& [key, im] : images_) {
    im.weighted->set_splat_normalisation(paths_per_pixel);
    im.unweighted->set_splat_normalisation(paths_per_pixel);
  }
  return images_;
}

namespace {
const char* kind_name(const bdpt::PathVertex& v) {
  switch (v.kind) {
    case bdpt::VertexKind::camera:
      return "camera";
    case bdpt::VertexKind::light:
      return v.at_infinity() ? "light@inf" : "light";
    case bdpt::VertexKind::surface:
      return v.is_delta() ? "specular" : "surface";
    case bdpt::VertexKind::escaped:
      return "escaped";
  }
  return "?";
}
}  // namespace

void PathPrinter::record(const StrategyRecord& r) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(
      out_,
      "pixel %d,%d sample %llu  strategy s=%d t=%d  weight %.6g%s  unweighted (%.6g %.6g %.6g)",
      r.sample.x, r.sample.y, static_cast<unsigned long long>(r.sample.index), r.s, r.t, r.weight,
      r.mis ? "" : " (light tracing)", r.unweighted.r, r.unweighted.g, r.unweighted.b);
  if (r.splat) std::fprintf(out_, "  splat at raster (%.3f, %.3f)", r.raster.x, r.raster.y);
  std::fprintf(out_, "\n");
  if (r.mis)
    std::fprintf(out_, "  pO %.6g  pN %.6g%s%s\n", r.mis->pdf_origin, r.mis->pdf_nee,
                 r.mis->delta_light ? "  delta light" : "",
                 r.mis->light_at_infinity ? "  light at infinity" : "");
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const bdpt::PathVertex& v = r.path[i];
    std::fprintf(out_, "  x%zu %-9s p (%.5g, %.5g, %.5g)", i, kind_name(v), v.p().x, v.p().y,
                 v.p().z);
    if (r.mis) {
      const bdpt::MisVertex& m = r.mis->vertices[i];
      std::fprintf(out_, "  pL %.6g  pE %.6g%s", m.pdf_light, m.pdf_camera,
                   m.delta ? "  delta" : "");
    }
    std::fprintf(out_, "\n");
  }
}

}  // namespace ruleta::render
