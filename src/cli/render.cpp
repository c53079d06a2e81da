// ruleta render [SCENE.pbrt]: renders a pbrt-v4 scene (or the built-in scene) to an image.
//
// Command-line values override the scene file's. --time-limit renders progressive passes
// until the time is up; Ctrl-C (SIGINT) or SIGTERM stops at the next pass boundary, writes
// the image of the passes completed and exits with 130. A scene that does not parse is one
// line `file:line:column: message` and exit code 2.
//
// Debugging bidirectional estimators: --write-strategies DIR writes, for bdpt and lighttracer,
// one image per strategy (s, t) of its MIS-weighted contribution (DIR/s1_t2.exr) and of its
// unweighted one (DIR/s1_t2_unweighted.exr); the weighted ones sum to the image. Light tracing
// has only the strategies (s, 1), each of weight 1 (the two images of a strategy are equal).
// --verbose with --pixel X,Y [--sample I] prints every camera sample (raster point, estimate)
// to stderr, and: for bdpt every strategy's vertices, densities and MIS weights; for
// lighttracer every splat of the pixel's light paths as strategy (s, 1) with its vertices; for
// path every vertex, light sample and MIS weight. path and randomwalk have no strategy images.
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.h"
#include "cli/integrate_support.h"
#include "cli/json.h"
#include "cli/number_parsing.h"
#include "io/builtin_scenes.h"
#include "io/files.h"
#include "io/image.h"
#include "io/pbrt/diagnostics.h"
#include "io/pbrt/parser.h"
#include "render/film.h"
#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/integrator.h"
#include "render/render_driver.h"
#include "render/scene_builder.h"

namespace ruleta::cli {
namespace {

std::atomic<bool> g_cancel{false};
extern "C" void on_signal(int) { g_cancel.store(true); }

// Installs SIGINT/SIGTERM handlers for the lifetime of the object, restoring the old ones.
class SignalGuard {
 public:
  SignalGuard() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

struct Args {
  std::string scene;
  std::string spp, maxdepth, threads = "0", seed = "0", time_limit, sample;
  std::string integrator, strategy = "mis", heuristic = "power";
  std::string resolution, outfile, variance, stats_json;
  bool quiet = false;
  std::string pixel;
  std::string write_strategies, strategies_format = "exr", png;
  bool verbose = false;
  bool strict = false;
  bool strategy_given = false, heuristic_given = false;
};

// "A<sep>B" with whole numbers in [lo, hi] (through parse_whole, so no overflow and no
// trailing text); any other form is one UsageError that shows the expected form.
std::pair<int, int> parse_int_pair(const std::string& text, const std::string& separators,
                                   const std::string& option, int lo, int hi,
                                   const std::string& form) {
  const auto fail = [&] {
    return UsageError(option + " must be " + form + ", got '" + text + "'");
  };
  const std::size_t at = text.find_first_of(separators);
  if (at == std::string::npos || text.find_first_of(separators, at + 1) != std::string::npos)
    throw fail();
  try {
    return {static_cast<int>(parse_whole(text.substr(0, at), option, lo, hi)),
            static_cast<int>(parse_whole(text.substr(at + 1), option, lo, hi))};
  } catch (const UsageError&) {
    throw fail();
  }
}

std::pair<int, int> parse_resolution(const std::string& text) {
  return parse_int_pair(text, "xX", "--resolution", 1, 32768, "WxH with 1 ≤ W, H ≤ 32768");
}

std::pair<int, int> parse_pixel(const std::string& text) {
  return parse_int_pair(text, ",", "--pixel", 0, 1 << 30, "X,Y (non-negative integers)");
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

render::Strategy parse_strategy(const std::string& s) {
  if (s == "bsdf") return render::Strategy::bsdf;
  if (s == "light") return render::Strategy::light;
  if (s == "mis") return render::Strategy::mis;
  throw UsageError("--strategy must be bsdf, light or mis, got '" + s + "'");
}

void write_output(const std::string& path, const render::Film& film, bool variance) {
  io::Image image;
  image.width = film.width();
  image.height = film.height();
  image.rgb = variance ? film.variance_image() : film.image();
  try {
    io::write_image(path, image);
  } catch (const io::ImageError& e) {
    throw UsageError(e.what());
  }
}

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(int done, int target, double seconds) {
    if (!enabled_) return;
    started_ = true;
    if (target > 0) {
      const int width = 30, filled = int(double(done) / target * width);
      const double eta = done > 0 ? seconds / done * (target - done) : 0.0;
      std::fprintf(stderr, "\r[%s%s] %d/%d spp  %.1f s  ETA %.1f s ",
                   std::string(filled, '=').c_str(), std::string(width - filled, ' ').c_str(), done,
                   target, seconds, eta);
    } else {
      std::fprintf(stderr, "\r%d spp  %.1f s ", done, seconds);
    }
    std::fflush(stderr);
  }
  // Ends the line (once), so that what prints next starts on its own.
  void finish() {
    if (enabled_ && started_) std::fprintf(stderr, "\n");
    started_ = false;
  }
  ~ProgressBar() { finish(); }

 private:
  bool enabled_;
  bool started_ = false;
};

int run(const Args& a) {
  const io::WarningSink note = [quiet = a.quiet](const io::SourceLocation& loc,
                                                 const std::string& msg) {
    if (!quiet) std::cerr << io::format_warning(loc, msg) << '\n';
  };
  // Each valid pbrt-v4 feature rendered otherwise: counted for the last line, an error with
  // --strict.
  int unsupported = 0;
  const io::WarningSink not_supported = [&](const io::SourceLocation& loc, const std::string& msg) {
    if (a.strict) throw io::ParseError(loc, msg + " (--strict)");
    ++unsupported;
    if (!a.quiet) std::cerr << io::format_warning(loc, msg) << '\n';
  };
  const io::Diagnostics diag(note, not_supported);
  io::SceneDescription description;
  try {
    description = a.scene.empty() ? io::parse_pbrt_string(io::builtin_scene_text(),
                                                          io::builtin_scene_name(), "", diag)
                                  : io::parse_pbrt_file(a.scene, diag);
  } catch (const io::ParseError& e) {
    throw LocatedError(e.what());
  }
  render::BuildOptions build;
  if (!a.resolution.empty()) build.resolution = parse_resolution(a.resolution);
  build.diag = diag;
  std::unique_ptr<render::Scene> scene;
  try {
    scene = render::build_scene(description, build);
  } catch (const io::ParseError& e) {
    throw LocatedError(e.what());
  }

  render::IntegratorSettings settings;
  settings.maxdepth = a.maxdepth.empty()
                          ? scene->settings.maxdepth
                          : static_cast<int>(parse_whole(a.maxdepth, "--maxdepth", 0, 100000));
  settings.strategy = parse_strategy(a.strategy);
  if (a.heuristic == "balance")
    settings.heuristic = mc::mis::balance();
  else if (a.heuristic == "power")
    settings.heuristic = mc::mis::power(2.0);
  else
    throw UsageError("--heuristic must be balance or power, got '" + a.heuristic + "'");
  const std::string integrator_name =
      a.integrator.empty() ? scene->settings.integrator : a.integrator;
  if (!render::integrator_registry().find(integrator_name))
    throw UsageError("--integrator: " + render::integrator_registry().unknown(integrator_name));
  // Options that the chosen integrator does not read are errors, not silently ignored.
  if (a.strategy_given && integrator_name != "path")
    throw UsageError("--strategy applies to --integrator path only (the integrator is " +
                     integrator_name + ")");
  if (a.heuristic_given && integrator_name != "path" && integrator_name != "bdpt")
    throw UsageError("--heuristic applies to --integrator path and bdpt only (the integrator is " +
                     integrator_name + ")");
  if (a.heuristic_given && integrator_name == "path" && settings.strategy != render::Strategy::mis)
    throw UsageError("--heuristic weights the two strategies of --strategy mis (the strategy is " +
                     a.strategy + ")");
  std::unique_ptr<render::StrategyImages> strategy_images;
  std::unique_ptr<render::PathPrinter> printer;
  if (!a.write_strategies.empty()) {
    if (integrator_name != "bdpt" && integrator_name != "lighttracer")
      throw UsageError("--write-strategies needs --integrator bdpt or lighttracer (" +
                       integrator_name + " records no strategies)");
    if (a.strategies_format != "exr" && a.strategies_format != "pfm" &&
        a.strategies_format != "png")
      throw UsageError("--strategies-format must be exr, pfm or png, got '" + a.strategies_format +
                       "'");
    if (!a.pixel.empty())
      throw UsageError("--write-strategies renders the whole image: drop --pixel");
    std::error_code ec;
    std::filesystem::create_directories(a.write_strategies, ec);
    if (ec || !std::filesystem::is_directory(a.write_strategies))
      throw UsageError("--write-strategies: cannot create directory '" + a.write_strategies + "'");
    strategy_images = std::make_unique<render::StrategyImages>(
        scene->camera->width(), scene->camera->height(), scene->filter, scene->sensor);
    settings.recorder = strategy_images.get();
  }
  if (a.verbose) {
    if (a.pixel.empty())
      throw UsageError("--verbose needs --pixel X,Y (it prints every path of that pixel)");
    if (strategy_images) throw UsageError("--verbose and --write-strategies cannot be combined");
    printer = std::make_unique<render::PathPrinter>(stderr);
    settings.recorder = printer.get();
    settings.trace = stderr;
  }
  std::unique_ptr<render::Integrator> integrator;
  try {
    integrator = render::make_integrator(integrator_name, *scene, settings);
  } catch (const io::ParseError& e) {  // the scene cannot be rendered so (a located reason)
    throw LocatedError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--integrator: ") + e.what());
  }

  render::RenderOptions options;
  if (!a.time_limit.empty()) {
    options.time_limit = parse_finite(a.time_limit, "--time-limit");
    if (!(options.time_limit > 0))
      throw UsageError("--time-limit must be positive, got '" + a.time_limit + "'");
  }
  // With --time-limit, --spp caps the passes (none by default).
  options.spp = !a.spp.empty() ? static_cast<int>(parse_whole(a.spp, "--spp", 1, 1u << 30))
                : options.time_limit > 0 ? 0
                                         : scene->settings.spp;
  options.seed = parse_seed(a.seed);
  options.threads = resolve_threads(static_cast<int>(parse_whole(a.threads, "--threads", 0, 4096)));
  options.cancel = &g_cancel;
  if (!a.pixel.empty()) options.only_pixel = parse_pixel(a.pixel);
  if (!a.sample.empty()) {
    if (!options.only_pixel) throw UsageError("--sample needs --pixel X,Y");
    options.only_sample = static_cast<int>(parse_whole(a.sample, "--sample", 0, 1u << 30));
  }
  const std::string outfile = a.outfile.empty() ? scene->settings.outfile : a.outfile;
  if (!io::is_writable_image(outfile))
    throw UsageError("--outfile '" + outfile + "': use .exr, .png or .pfm");
  if (!a.png.empty() && lower_extension(a.png) != ".png")
    throw UsageError("--png '" + a.png + "': the file must end in .png");
  if (!a.variance.empty() && !io::is_writable_image(a.variance))
    throw UsageError("--variance '" + a.variance + "': use .exr, .png or .pfm");
  // Every output must be creatable before the render starts, not fail at its end.
  for (const auto& [option, path] : {std::pair<const char*, std::string>{"--outfile", outfile},
                                     {"--png", a.png},
                                     {"--variance", a.variance},
                                     {"--stats-json", a.stats_json}}) {
    if (path.empty()) continue;
    try {
      io::check_can_create(path);
    } catch (const io::FileError& e) {
      throw UsageError(std::string(option) + " '" + path + "': " + e.what());
    }
  }

  if (a.verbose)
    options.on_sample = [](const render::CameraSample& cs, const render::Ray& ray,
                           const render::Rgb& L) {
      std::fprintf(stderr,
                   "camera sample: pixel %d,%d sample %llu raster (%.4f, %.4f) ray d (%.5f, %.5f, "
                   "%.5f)  L (%.6g %.6g %.6g)\n",
                   cs.x, cs.y, static_cast<unsigned long long>(cs.index), cs.raster.x, cs.raster.y,
                   ray.d.x, ray.d.y, ray.d.z, L.r, L.g, L.b);
    };
  render::Film film(scene->camera->width(), scene->camera->height(), scene->sensor);
  ProgressBar bar(!a.quiet && isatty(STDERR_FILENO));
  options.progress = [&bar](int done, int target, double s) { bar.update(done, target, s); };
  render::RenderStats stats;
  {
    g_cancel.store(false);
    SignalGuard guard;
    try {
      stats = render::render(*scene, *integrator, film, options);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  bar.finish();
  write_output(outfile, film, false);
  if (!a.png.empty()) write_output(a.png, film, false);
  if (!a.variance.empty()) write_output(a.variance, film, true);
  if (strategy_images) {
    const double paths_per_pixel =
        double(stats.camera_samples) / (double(film.width()) * film.height());
    for (auto& [key, im] : strategy_images->images(paths_per_pixel)) {
      const std::string base =
          a.write_strategies + "/s" + std::to_string(key.first) + "_t" + std::to_string(key.second);
      write_output(base + "." + a.strategies_format, *im.weighted, false);
      write_output(base + "_unweighted." + a.strategies_format, *im.unweighted, false);
    }
  }

  if (!a.stats_json.empty()) {
    JsonObject j;
    j.add("scene", a.scene.empty() ? std::string(io::builtin_scene_name()) : a.scene)
        .add("integrator", integrator_name)
        .add("strategy", a.strategy)
        .add("heuristic", a.heuristic)
        .add("width", film.width())
        .add("height", film.height())
        .add("maxdepth", settings.maxdepth)
        .add("spp", stats.spp)
        .add("seconds", stats.seconds)
        .add("camera_samples", stats.camera_samples)
        .add("samples_per_second", stats.samples_per_second())
        .add("rays", stats.rays)
        .add("shadow_rays", stats.shadow_rays)
        .add("rays_per_second", stats.rays_per_second())
        .add("nan_samples", stats.nan_samples)
        .add("interrupted", stats.interrupted)
        .add("threads", options.threads)
        .add("seed", options.seed)
        .add("outfile", outfile);
    std::ofstream f(a.stats_json);
    if (!f) throw UsageError("--stats-json: cannot write '" + a.stats_json + "'");
    f << j.str() << '\n';
  }
  if (!a.quiet || stats.interrupted) {
    std::cout << (stats.interrupted ? "interrupted: " : "") << "wrote " << outfile << " ("
              << film.width() << "x" << film.height() << ", " << stats.spp << " spp)\n"
              << "time        " << format_number(stats.seconds) << " s\n"
              << "samples     " << stats.camera_samples << " ("
              << format_rate(stats.samples_per_second()) << " camera samples/s)\n"
              << "rays        " << stats.rays << " (" << format_rate(stats.rays_per_second())
              << " rays/s)\n";
    if (stats.nan_samples)
      std::cout << "nan/inf     " << stats.nan_samples << " samples kept out of the film\n";
  }
  if (unsupported > 0 && !a.quiet)
    std::cerr << "rendered with " << unsupported << " unsupported feature"
              << (unsupported == 1 ? "" : "s") << " (see warnings; --strict makes them errors)\n";
  return stats.interrupted ? exit_interrupted : exit_ok;
}

}  // namespace

void register_render(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render", "Render a pbrt-v4 scene (default: the built-in scene)");
  cmd->add_option("SCENE", a->scene, "scene file in pbrt-v4 format");
  cmd->add_option(
      "--spp", a->spp,
      "samples per pixel (overrides the scene's Sampler pixelsamples; 1e3 and 2^10 work)");
  std::string integrators = "integrator (default: the scene's Integrator):";
  for (const auto& p : render::integrator_registry().plugins())
    integrators += "\n  " + std::string(p.name) + ": " + std::string(p.summary);
  cmd->add_option("--integrator", a->integrator, integrators);
  cmd->add_option("--strategy", a->strategy, "path: bsdf, light or mis")->capture_default_str();
  cmd->add_option("--heuristic", a->heuristic,
                  "path (with --strategy mis) and bdpt: MIS weights, balance or power (β = 2)")
      ->capture_default_str();
  cmd->add_option("--maxdepth", a->maxdepth,
                  "maximum path depth as pbrt counts it (1 = direct light)");
  cmd->add_option("--resolution", a->resolution, "WxH (overrides the scene's Film)");
  cmd->add_option("--outfile", a->outfile, "output image: .exr (linear), .png (sRGB) or .pfm");
  cmd->add_option("--threads,--nthreads", a->threads, "worker threads (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed,
                  "seed ≥ 0: the same seed gives the same image with any --threads")
      ->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "render passes until SECONDS have passed");
  cmd->add_option("--variance", a->variance,
                  "also write the per-pixel variance of the mean to this image");
  cmd->add_option("--stats-json", a->stats_json,
                  "write render statistics as one JSON object to this file");
  cmd->add_option("--pixel", a->pixel, "render only pixel X,Y");
  cmd->add_option("--sample", a->sample, "with --pixel: only sample I");
  cmd->add_option("--write-strategies", a->write_strategies,
                  "bdpt, lighttracer: write DIR/sS_tT.exr (MIS-weighted) and "
                  "DIR/sS_tT_unweighted.exr per strategy");
  cmd->add_option("--strategies-format", a->strategies_format,
                  "--write-strategies images: exr, pfm or png")
      ->capture_default_str();
  cmd->add_option("--png", a->png, "also write the image to this .png file (sRGB, for figures)");
  cmd->add_flag("--verbose", a->verbose,
                "with --pixel: print camera samples and (bdpt, lighttracer, path) path vertices, "
                "pdfs, MIS weights");
  cmd->add_flag("--quiet", a->quiet, "no progress bar, warnings or summary");
  cmd->add_flag(
      "--strict", a->strict,
      "a valid pbrt-v4 feature that Ruleta does not support (a warning otherwise) is an error");
  cmd->callback([a, cmd, &exit_code] {
    a->strategy_given = cmd->count("--strategy") > 0;
    a->heuristic_given = cmd->count("--heuristic") > 0;
    exit_code = run(*a);
  });
}

}  // namespace ruleta::cli
