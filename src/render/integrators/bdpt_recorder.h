// A window into BDPT (and light tracing): the integrator tells a recorder about every strategy
// it evaluates — (s, t), the full path, its densities, the contribution before and after the
// MIS weight. Used for per-strategy images (--write-strategies), --verbose, and the tests of
// the MIS weights. Recorders are called from the render threads: they synchronise themselves.
#pragma once

#include <span>

#include "render/integrators/bdpt_mis.h"
#include "render/integrators/bdpt_vertex.h"
#include "render/integrators/integrator.h"

namespace ruleta::render {

struct StrategyRecord {
  int s = 0, t = 0;
  CameraSample sample;
  bool splat = false;  // t = 1: the contribution goes to `raster`, not to the sample's pixel
  Vec2 raster;
  Rgb unweighted;                          // the strategy's estimate alone
  double weight = 0.0;                     // its MIS weight
  std::span<const bdpt::PathVertex> path;  // x_0 (light) … x_{n−1} (camera)
  const bdpt::MisPath* mis = nullptr;      // the densities the weight was computed from;
                                           // null for light tracing (weight 1, no MIS)
};

class BdptRecorder {
 public:
  virtual ~BdptRecorder() = default;
  virtual void record(const StrategyRecord& r) = 0;
};

}  // namespace ruleta::render

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "render/film.h"

namespace ruleta::render {

// Veach's figure 10.3: one image per strategy (s, t) of its MIS-weighted contribution and one
// of its unweighted contribution. Camera-side strategies (t ≥ 2) add to the sample's pixel, t = 1
// strategies are splatted through the filter; both are divided by the samples (= light paths)
// per pixel, so the weighted images sum to the integrator's image. Memory: two films per
// strategy used. Thread-safe (one lock).
class StrategyImages final : public BdptRecorder {
 public:
  // `sensor`: the film's (sensor.h), so the images are on the scale of the render's.
  StrategyImages(int width, int height, const Filter& filter, const Sensor& sensor = {})
      : width_(width), height_(height), filter_(filter), sensor_(sensor) {}
  void record(const StrategyRecord& r) override;
  struct Images {
    std::unique_ptr<Film> weighted, unweighted;
  };
  // After the render: normalise by the light paths per pixel (RenderStats camera samples / pixels).
  std::map<std::pair<int, int>, Images>& images(double paths_per_pixel);

 private:
  int width_, height_;
  Filter filter_;
  Sensor sensor_;
  std::mutex mutex_;
  std::map<std::pair<int, int>, Images> images_;
};

// --verbose: prints every strategy of every camera sample — (s, t), the vertices x_0 … x_{n−1}
// with their kind, position and (when the record has MIS densities: bdpt) densities pL, pE,
// the contribution and its MIS weight (light tracing: weight 1, no densities).
class PathPrinter final : public BdptRecorder {
 public:
  explicit PathPrinter(std::FILE* out) : out_(out) {}
  void record(const StrategyRecord& r) override;

 private:
  std::FILE* out_;
  std::mutex mutex_;
};

}  // namespace ruleta::render
