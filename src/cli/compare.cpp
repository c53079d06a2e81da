// ruleta compare IMAGE REFERENCE: how far a render is from a reference image.
//
//   ruleta compare render.exr reference.exr [--json]
//
// Prints the mean of each image and the error metrics of io/image_metrics.h, each averaged over
// all pixels and the three channels: RMSE √⟨(a−b)²⟩, relative MSE ⟨(a−b)²/(b²+ε)⟩ with
// ε = 1e-2, and mean absolute error ⟨|a−b|⟩ (a = IMAGE, b = REFERENCE). Any format read_image
// knows (.exr, .pfm, .hdr, .png — PNG is decoded to linear). Images of different sizes, or a
// file that cannot be read, give one line on stderr and exit code 2. `--json` prints one
// object: width, height, mean, mean_reference, rmse, relmse, mae, mse, nonfinite.
//
//   --region NAME=X0,Y0,X1,Y1   (repeatable) also the metrics over the pixel rectangle
//                               [X0, X1) × [Y0, Y1) of both images; JSON: "regions", an array
//                               of {name, x0, y0, x1, y1, mean, mean_reference, ratio, rmse,
//                               relmse, mae} with ratio = mean / mean_reference.
//   --downsample-reference      a reference k times the image's size on both axes (integer k)
//                               is box-filtered to the image's size first.
//   --variance FILE             the image's per-pixel variance (`ruleta render --variance`):
//                               adds relmse_noise = ⟨σ²/(b² + ε)⟩, the relative MSE the image's
//                               own noise is expected to contribute (io::expected_relmse), over
//                               the image and each region.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/integrate_support.h"
#include "cli/json.h"
#include "io/image.h"
#include "io/image_metrics.h"

namespace ruleta::cli {
namespace {

struct Args {
  std::string image, reference, variance;
  std::vector<std::string> regions;
  bool json = false, downsample_reference = false;
};

struct NamedRegion {
  std::string name;
  io::PixelRect rect;
};

NamedRegion parse_region(const std::string& text) {
  const auto eq = text.find('=');
  io::PixelRect r;
  char c1 = 0, c2 = 0, c3 = 0, extra = 0;
  if (eq == std::string::npos || eq == 0 ||
      std::sscanf(text.c_str() + eq + 1, "%d%c%d%c%d%c%d%c", &r.x0, &c1, &r.y0, &c2, &r.x1, &c3,
                  &r.y1, &extra) != 7 ||
      c1 != ',' || c2 != ',' || c3 != ',')
    throw UsageError("--region must be NAME=X0,Y0,X1,Y1, got '" + text + "'");
  return {text.substr(0, eq), r};
}

io::Image read_or_usage_error(const std::string& path) {
  try {
    return io::read_image(path);
  } catch (const io::ImageError& e) {
    throw UsageError(e.what());
  }
}

std::string size_text(const io::Image& im) {
  return std::to_string(im.width) + "×" + std::to_string(im.height);
}

void run(const Args& a) {
  const io::Image image = read_or_usage_error(a.image);
  io::Image reference = read_or_usage_error(a.reference);
  if (a.downsample_reference &&
      (reference.width != image.width || reference.height != image.height)) {
    const int k = reference.width / image.width;
    if (k < 1 || reference.width != k * image.width || reference.height != k * image.height)
      throw UsageError("--downsample-reference: " + a.reference + " (" + size_text(reference) +
                       ") is not an integer multiple of " + a.image + " (" + size_text(image) +
                       ")");
    reference = io::downsample_box(reference, k);
  }
  if (image.width != reference.width || image.height != reference.height)
    throw UsageError("image sizes differ: " + a.image + " is " + std::to_string(image.width) + "×" +
                     std::to_string(image.height) + ", " + a.reference + " is " +
                     std::to_string(reference.width) + "×" + std::to_string(reference.height));
  std::vector<NamedRegion> regions;
  for (const std::string& text : a.regions) {
    regions.push_back(parse_region(text));
    const io::PixelRect& r = regions.back().rect;
    if (!(0 <= r.x0 && r.x0 < r.x1 && r.x1 <= image.width && 0 <= r.y0 && r.y0 < r.y1 &&
          r.y1 <= image.height))
      throw UsageError("--region '" + text + "' is empty or not inside the " + size_text(image) +
                       " image");
  }
  std::optional<io::Image> variance;
  if (!a.variance.empty()) {
    variance = read_or_usage_error(a.variance);
    if (variance->width != image.width || variance->height != image.height)
      throw UsageError("--variance " + a.variance + " is " + size_text(*variance) +
                       ", the image is " + size_text(image));
  }
  const io::ImageComparison c = io::compare_images(image, reference);
  const auto noise = [&](const io::PixelRect& r) {
    return io::expected_relmse(*variance, reference, r);
  };
  if (a.json) {
    JsonObject j;
    j.add("width", c.width)
        .add("height", c.height)
        .add("mean", c.mean)
        .add("mean_reference", c.mean_reference)
        .add("rmse", c.rmse)
        .add("relmse", c.relmse)
        .add("mae", c.mae)
        .add("mse", c.mse)
        .add("relmse_epsilon", io::relmse_epsilon)
        .add("nonfinite", c.nonfinite);
    if (variance) j.add("relmse_noise", noise(io::whole(image)));
    if (!regions.empty()) {
      std::vector<JsonObject> list;
      for (const NamedRegion& region : regions) {
        const io::PixelRect& r = region.rect;
        const io::ImageComparison rc = io::compare_images(image, reference, r);
        JsonObject o;
        o.add("name", region.name)
            .add("x0", r.x0)
            .add("y0", r.y0)
            .add("x1", r.x1)
            .add("y1", r.y1)
            .add("mean", rc.mean)
            .add("mean_reference", rc.mean_reference)
            .add("ratio", rc.mean / rc.mean_reference)
            .add("rmse", rc.rmse)
            .add("relmse", rc.relmse)
            .add("mae", rc.mae);
        if (variance) o.add("relmse_noise", noise(r));
        list.push_back(o);
      }
      j.add("regions", list);
    }
    std::cout << j.str() << '\n';
    return;
  }
  std::cout << "size        " << c.width << "×" << c.height << '\n'
            << "mean        " << format_number(c.mean) << "  (" << a.image << ")\n"
            << "reference   " << format_number(c.mean_reference) << "  (" << a.reference << ")\n"
            << "rmse        " << format_number(c.rmse) << '\n'
            << "relmse      " << format_number(c.relmse)
            << "  (ε = " << format_number(io::relmse_epsilon) << ")\n"
            << "mae         " << format_number(c.mae) << '\n';
  if (variance)
    std::cout << "noise       " << format_number(noise(io::whole(image)))
              << "  (expected relmse from --variance)\n";
  for (const NamedRegion& region : regions) {
    const io::PixelRect& r = region.rect;
    const io::ImageComparison rc = io::compare_images(image, reference, r);
    std::cout << "region      " << region.name << " [" << r.x0 << "," << r.x1 << ")×[" << r.y0
              << "," << r.y1 << "): mean " << format_number(rc.mean) << ", reference "
              << format_number(rc.mean_reference) << ", ratio "
              << format_number(rc.mean / rc.mean_reference) << ", relmse "
              << format_number(rc.relmse);
    if (variance) std::cout << ", noise " << format_number(noise(r));
    std::cout << '\n';
  }
  if (c.nonfinite)
    std::cout << "nonfinite   " << c.nonfinite
              << " values are NaN or infinite (the metrics are not meaningful)\n";
}

}  // namespace

void register_compare(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare", "error metrics (RMSE, relative MSE, MAE) of an image against a reference");
  cmd->add_option("IMAGE", args->image, "the image to judge (.exr, .pfm, .hdr, .png)")->required();
  cmd->add_option("REFERENCE", args->reference, "the reference image, of the same size")
      ->required();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_option("--region", args->regions,
                  "NAME=X0,Y0,X1,Y1: also the metrics over pixels [X0,X1)×[Y0,Y1) (repeatable)");
  cmd->add_flag("--downsample-reference", args->downsample_reference,
                "box-filter a reference k× the image's size (integer k) down to it first");
  cmd->add_option("--variance", args->variance,
                  "the image's per-pixel variance: adds the relmse its noise explains");
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = exit_ok;
  });
}

}  // namespace ruleta::cli
