#include "render/render_driver.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "mc/parallel.h"

namespace ruleta::render {

namespace {
struct Tile {
  int x0, y0, x1, y1;
};

struct TileStats {
  PathStats path;
  std::uint64_t samples = 0, nan = 0;
};

// One camera sample of pixel (x, y) with index `sample`; splats go to the tile's buffer.
inline void render_sample(const Scene& scene, const Integrator& integrator, Film& film, int x,
                          int y, std::uint64_t sample, std::uint64_t seed, TileStats& stats,
                          SplatBuffer& splats, const RenderOptions& options) {
  const std::uint64_t pixel = static_cast<std::uint64_t>(y) * film.width() + x;
  PixelSampler sampler(seed, pixel, sample);
  const Vec2 offset = scene.filter.sample(sampler.get2d());
  const Vec2 raster{x + 0.5 + offset.x, y + 0.5 + offset.y};
  // The lens sample is drawn only for a lens: a pinhole's samples keep their numbers.
  const Camera& camera = *scene.camera;
  const Vec2 u_lens = camera.has_lens() ? sampler.get2d() : Vec2{0.5, 0.5};
  const Ray ray = camera.generate_ray(raster, u_lens);
  const CameraSample cs{x, y, sample, raster};
  const Rgb L = integrator.li_with_splats(cs, ray, sampler, stats.path, splats);
  if (options.on_sample) options.on_sample(cs, ray, L);
  ++stats.samples;
  if (!L.is_finite()) {
    ++stats.nan;
    return;
  }
  film.add_sample(x, y, L);
}
// The pass's splats, in tile order and in each tile in the order they were made, so every
// pixel sums its splats in an order that does not depend on the threads. Rows are split into
// fixed bands, one task each; every band reads all splats and keeps the rows it owns.
void add_splats(const Scene& scene, Film& film, const std::vector<Tile>& tiles,
                std::vector<SplatBuffer>& splats, std::vector<TileStats>& stats, bool serial) {
  std::size_t count = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    for (Splat& s : splats[t])
      if (!s.value.is_finite()) {
        s.value = Rgb{};
        ++stats[t].nan;
      }
    count += splats[t].size();
  }
  if (count == 0) return;
  const int bands = serial ? 1 : std::min(film.height(), 16);
  auto band = [&](int b) {
    const int y0 = film.height() * b / bands, y1 = film.height() * (b + 1) / bands;
    for (const SplatBuffer& buffer : splats)
      for (const Splat& s : buffer)
        if (!s.value.is_black()) film.add_splat(s.raster, s.value, scene.filter, y0, y1);
  };
  if (bands == 1) {
    band(0);
    return;
  }
  tbb::parallel_for(0, bands, band);
}
}  // namespace

RenderStats render(const Scene& scene, const Integrator& integrator, Film& film,
                   const RenderOptions& options) {
  if (!scene.camera) throw std::invalid_argument("render: the scene has no camera");
  if (film.width() != scene.camera->width() || film.height() != scene.camera->height())
    throw std::invalid_argument("render: film and camera resolutions differ");
  if (options.spp < 0 || (options.spp == 0 && !(options.time_limit > 0)))
    throw std::invalid_argument("render: need spp > 0 or a time limit");
  if (scene.footprint)
    scene.footprint->set_samples_per_pixel(options.spp > 0 ? options.spp : scene.settings.spp);
  const mc::Stopwatch clock;
  RenderStats total;

  std::vector<Tile> tiles;
  const int ts = std::max(1, options.tile_size);
  if (options.only_pixel) {
    const auto [px, py] = *options.only_pixel;
    if (px < 0 || py < 0 || px >= film.width() || py >= film.height())
      throw std::invalid_argument("render: --pixel outside the image");
    tiles.push_back({px, py, px + 1, py + 1});
  } else {
    for (int y = 0; y < film.height(); y += ts)
      for (int x = 0; x < film.width(); x += ts)
        tiles.push_back({x, y, std::min(x + ts, film.width()), std::min(y + ts, film.height())});
  }

  std::vector<TileStats> tile_stats(tiles.size());
  std::vector<SplatBuffer> tile_splats(tiles.size());
  std::uint64_t pixels_per_pass = 0;
  for (const Tile& t : tiles) pixels_per_pass += std::uint64_t(t.x1 - t.x0) * (t.y1 - t.y0);
  std::uint64_t light_paths = 0;  // one per camera sample
  const double n_pixels = double(film.width()) * film.height();
  const int target = options.spp;
  // One arena for the whole render: passes are short, and an arena per pass costs more
  // than a pass of a small image.
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    for (int pass = 0;; ++pass) {
      if (target > 0 && pass >= target) break;
      if (options.only_sample && pass > 0) break;
      if (pass > 0 && options.time_limit > 0 && clock.seconds() >= options.time_limit) break;
      if (options.cancel && options.cancel->load()) {
        total.interrupted = true;
        break;
      }
      const std::uint64_t sample =
          options.only_sample ? std::uint64_t(*options.only_sample) : std::uint64_t(pass);
      auto run_tile = [&](std::size_t t) {
        const Tile& tile = tiles[t];
        tile_splats[t].clear();
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x)
            render_sample(scene, integrator, film, x, y, sample, options.seed, tile_stats[t],
                          tile_splats[t], options);
      };
      if (tiles.size() == 1 || options.threads == 1) {
        for (std::size_t t = 0; t < tiles.size(); ++t) run_tile(t);
      } else {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size(), 1),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t t = r.begin(); t != r.end(); ++t) run_tile(t);
                          });
      }
      add_splats(scene, film, tiles, tile_splats, tile_stats, options.threads == 1);
      light_paths += pixels_per_pass;
      film.set_splat_normalisation(double(light_paths) / n_pixels);
      ++total.spp;
      if (options.progress) options.progress(total.spp, target, clock.seconds());
    }
  });
  for (const TileStats& s : tile_stats) {
    total.rays += s.path.rays;
    total.shadow_rays += s.path.shadow_rays;
    total.camera_samples += s.samples;
    total.nan_samples += s.nan;
  }
  total.seconds = clock.seconds();
  return total;
}

}  // namespace ruleta::render
