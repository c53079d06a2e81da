// BDPT's MIS weights on paths the integrator really makes (recorded through BdptRecorder) in
// test scenes with diffuse, glossy and specular (mirror, glass) surfaces and area, sphere,
// point and spot (delta position), distant (delta direction) and infinite lights, for the balance
// and the power heuristic:
// - the densities the integrator assembled incrementally from its two sub-paths equal those
//   recomputed from the full path's vertices alone (bdpt::full_path_densities), also when x_0
//   is at infinity (infinite lights, constant and lat-long image, and distant lights: light
//   sub-paths start there, so pO and pL_1 enter the weights);
// - the weight the integrator used equals p_s^β / Σ_j p_j^β computed here by plain products
//   over the strategies that can make the path (an independent implementation);
// - over all strategies that can make a path, strategy_weight sums to 1; no weight is NaN;
// - on scenes with an infinite or distant light, strategies s ≥ 2 from a light vertex at
//   infinity are made and get weight > 0 (light sub-paths from those lights exist);
// - what a surface vertex caches for the connections (its BSDF's flags, and ω_o — the direction
//   to its own sub-path predecessor — in the shading frame) is what it would recompute (exactly:
//   the same expressions on the same stored positions).
// Deterministic (fixed seeds, no statistics): tolerances are rounding only.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "io/image.h"
#include "render/bidir_scenes.h"
#include "render/integrators/bdpt_connect.h"
#include "render/integrators/bdpt_recorder.h"
#include "render/integrators/camera_connection.h"
#include "render/render_scene_util.h"
#include "support/param_name.h"

namespace ruleta::test {
namespace {

using render::bdpt::MisPath;
using render::bdpt::MisVertex;
using render::bdpt::PathVertex;

struct Recorded {
  int s, t;
  double weight;
  std::vector<PathVertex> path;
  std::vector<MisVertex> mis;
  MisPath header;
};

class Collector final : public render::BdptRecorder {
 public:
  void record(const render::StrategyRecord& r) override {
    std::lock_guard<std::mutex> lock(m_);
    if (records.size() >= 4000) return;
    Recorded c{r.s,
               r.t,
               r.weight,
               {r.path.begin(), r.path.end()},
               {r.mis->vertices.begin(), r.mis->vertices.end()},
               *r.mis};
    records.push_back(std::move(c));
  }
  std::vector<Recorded> records;

 private:
  std::mutex m_;
};

// p_j by plain products (bdpt_mis.h), 0 for strategies that cannot make the path.
double strategy_density(const MisPath& m, int j) {
  if (!render::bdpt::strategy_allowed(m, j)) return 0.0;
  const auto& v = m.vertices;
  const int n = int(v.size());
  double p = j == 0 ? 1.0 : (j == 1 ? m.pdf_nee : m.pdf_origin);
  for (int i = 1; i < j; ++i) p *= v[i].pdf_light;
  for (int i = j; i < n; ++i) p *= v[i].pdf_camera;
  return p;
}

double direct_weight(const MisPath& m, int s, double beta) {
  double sum = 0.0;
  for (int j = 0; j < int(m.vertices.size()); ++j) sum += std::pow(strategy_density(m, j), beta);
  return std::pow(strategy_density(m, s), beta) / sum;
}

// Incremental and recomputed densities see the same vertices through slightly different
// positions (sampled directions vs directions between the hit points, which carry the
// self-intersection offsets and single-precision hits), so they agree to ~1e-4 relative near
// close vertices; bookkeeping errors (a wrong vertex, direction or measure) are O(1). Segments
// shorter than kShort (scene size 2) — inter-reflections deep in a corner — are not compared:
// there the offsets are a sizeable part of the distance — nor grazing ones
// (ill_conditioned_segment below); together about 0.4 % of the 2.3·10⁵ segments checked.
constexpr double kGeometryTolerance = 2e-3, kShort = 0.02;

bool short_segment(const PathVertex& a, const PathVertex& b) {
  return !a.at_infinity() && !b.at_infinity() && render::length(a.p() - b.p()) < kShort;
}

// Beyond short segments, a grazing one: the recomputed direction between the hit points is off
// the sampled one by up to δ = (off_a + off_b)/len (each point sits up to its self-intersection
// offset off the sampled ray), and a cosine |cos θ| at an end moves by up to δ, i.e. by δ/|cos θ|
// relative. Segments where that bound exceeds a quarter of the tolerance are not compared
// (the camera has no surface and no offset).
bool ill_conditioned_segment(const PathVertex& a, const PathVertex& b) {
  if (short_segment(a, b)) return true;
  if (a.at_infinity() || b.at_infinity()) return false;
  const render::Vec3 d = b.p() - a.p();
  const double len = render::length(d), delta = (a.si.offset + b.si.offset) / len;
  for (const PathVertex* v : {&a, &b}) {
    const double nn = render::length(v->si.ng);
    if (!(nn > 0.0)) continue;
    const double cos_theta = std::abs(render::dot(d, v->si.ng)) / (len * nn);
    if (delta > 0.25 * kGeometryTolerance * cos_theta) return true;
  }
  return false;
}

bool close(double a, double b, double rel) {
  return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + 1e-300;
}

// Scenes lit by an infinite light alone (through the open front of the box): a constant one, or
// a 2:1 lat-long image with a bright patch (so pdf_dir varies strongly with the direction).
enum class Sky { none, constant, image };

std::string sky_map_file() {
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "ruleta_bdpt_sky.pfm").string();
  io::Image img = io::make_image(16, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c)
        img.at(x, y, c) = float(0.2 + 0.1 * c + ((x == 11 && y == 4) ? 40.0 : 0.0));
  io::write_image(path, img);
  return path;
}

// bidir_scene with its distant light replaced by an infinite light.
std::string sky_scene(Sky sky, BidirObject object, int w, int h) {
  std::string s = bidir_scene(BidirLight::distant, object, w, h);
  const auto at = s.find("LightSource \"distant\"");
  const auto end = s.find('\n', at);
  const std::string light =
      sky == Sky::constant
          ? "LightSource \"infinite\" \"rgb L\" [ 0.5 0.6 0.8 ]"
          : "LightSource \"infinite\" \"string filename\" [ \"" + sky_map_file() + "\" ]";
  return s.replace(at, end - at, light);
}

struct MisCase {
  BidirLight light;
  BidirObject object;
  const char* label;
  Sky sky = Sky::none;
};

class BdptMis : public ::testing::TestWithParam<MisCase> {};

TEST_P(BdptMis, WeightsOfEveryPathSumToOne) {
  const MisCase c = GetParam();
  const auto scene = scene_from_text(c.sky == Sky::none ? bidir_scene(c.light, c.object, 12, 12)
                                                        : sky_scene(c.sky, c.object, 12, 12));
  const bool light_at_infinity = c.sky != Sky::none || c.light == BidirLight::area_and_infinite ||
                                 c.light == BidirLight::distant;
  for (const mc::mis::Heuristic h : {mc::mis::balance(), mc::mis::power(2.0)}) {
    const double beta = h.kind == mc::mis::Kind::balance ? 1.0 : h.parameter;
    Collector rec;
    render::IntegratorSettings s;
    s.maxdepth = 6;
    s.heuristic = h;
    s.recorder = &rec;
    render_scene(*scene, "bdpt", 2, s, 9, 1);
    ASSERT_GT(rec.records.size(), 100u) << c.label;
    const render::bdpt::Context ctx{*scene, s, render::splat_margin(scene->filter)};
    int with_delta = 0, long_paths = 0, from_infinity = 0;
    for (const Recorded& r : rec.records) {
      const int n = int(r.path.size());
      ASSERT_EQ(n, r.s + r.t);
      ASSERT_TRUE(std::isfinite(r.weight)) << c.label;
      std::vector<MisVertex> out;
      const MisPath full = render::bdpt::full_path_densities(ctx, r.path, out);
      MisPath used = r.header;
      used.vertices = r.mis;
      for (int i = 0; i < n; ++i) {
        const PathVertex& v = r.path[i];
        if (v.kind != render::bdpt::VertexKind::surface) continue;
        ASSERT_NE(v.bsdf, nullptr);
        EXPECT_EQ(v.is_delta(), v.bsdf->is_specular()) << c.label;
        EXPECT_EQ(v.connectible(), v.bsdf->has_smooth_part()) << c.label;
        // Light-side vertices (i < s) came from x_{i−1}, camera-side ones from x_{i+1}.
        const PathVertex& pred = i < r.s ? r.path[i - 1] : r.path[i + 1];
        EXPECT_TRUE(v.wo_local == v.si.shading.to_local(render::bdpt::direction(v, pred)))
            << c.label << " s=" << r.s << " t=" << r.t << " i=" << i;
      }
      // Incremental densities = recomputed ones (where they enter a weight).
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(used.vertices[i].delta, full.vertices[i].delta)
            << c.label << " s=" << r.s << " t=" << r.t << " i=" << i;
        if (i >= 1 && !ill_conditioned_segment(r.path[i], r.path[i - 1])) {
          EXPECT_TRUE(
              close(used.vertices[i].pdf_light, full.vertices[i].pdf_light, kGeometryTolerance))
              << c.label << " pL s=" << r.s << " t=" << r.t << " i=" << i << ": "
              << used.vertices[i].pdf_light << " vs " << full.vertices[i].pdf_light;
        }
        if (i <= n - 2 && !(full.delta_light && i == 0) &&
            !ill_conditioned_segment(r.path[i], r.path[i + 1])) {
          EXPECT_TRUE(
              close(used.vertices[i].pdf_camera, full.vertices[i].pdf_camera, kGeometryTolerance))
              << c.label << " pE s=" << r.s << " t=" << r.t << " i=" << i << ": "
              << used.vertices[i].pdf_camera << " vs " << full.vertices[i].pdf_camera;
        }
      }
      EXPECT_TRUE(close(used.pdf_origin, full.pdf_origin, 1e-6))
          << c.label << " pO s=" << r.s << " t=" << r.t << ": " << used.pdf_origin << " vs "
          << full.pdf_origin;
      from_infinity += r.s >= 2 && full.light_at_infinity && r.weight > 0.0;
      bool has_unreliable = false;
      for (int i = 0; i + 1 < n; ++i)
        has_unreliable = has_unreliable || ill_conditioned_segment(r.path[i], r.path[i + 1]);
      if (!ill_conditioned_segment(r.path[0], r.path[1])) {
        EXPECT_TRUE(close(used.pdf_nee, full.pdf_nee, kGeometryTolerance))
            << c.label << " pN s=" << r.s << " t=" << r.t << ": " << used.pdf_nee << " vs "
            << full.pdf_nee;
      }
      EXPECT_EQ(used.delta_light, full.delta_light);
      EXPECT_EQ(used.light_at_infinity, full.light_at_infinity);
      // The weight used = the plain-product weight of the full path.
      if (!has_unreliable) {
        EXPECT_TRUE(close(r.weight, direct_weight(full, r.s, beta), 1e-2))
            << c.label << " s=" << r.s << " t=" << r.t << ": " << r.weight << " vs "
            << direct_weight(full, r.s, beta);
      }
      // Sum over every strategy that can make this path.
      double sum = 0.0;
      for (int j = 0; j < n; ++j) {
        const double w = render::bdpt::strategy_weight(full, j, h);
        ASSERT_TRUE(std::isfinite(w));
        if (strategy_density(full, j) > 0.0) {
          EXPECT_TRUE(close(w, direct_weight(full, j, beta), 1e-9));
        }
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-9) << c.label << " s=" << r.s << " t=" << r.t;
      for (int i = 1; i < n - 1; ++i) with_delta += full.vertices[i].delta;
      long_paths += n >= 6;
    }
    if (c.object == BidirObject::glass || c.object == BidirObject::mirror) {
      EXPECT_GT(with_delta, 0) << c.label;
    }
    EXPECT_GT(long_paths, 0) << c.label;
    if (light_at_infinity) {
      EXPECT_GT(from_infinity, 0) << c.label;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BdptMis,
    ::testing::Values(MisCase{BidirLight::area, BidirObject::diffuse, "area diffuse"},
                      MisCase{BidirLight::point, BidirObject::mirror, "point mirror"},
                      MisCase{BidirLight::spot, BidirObject::glossy, "spot glossy"},
                      MisCase{BidirLight::sphere, BidirObject::glass, "sphere glass"},
                      MisCase{BidirLight::area, BidirObject::glossy, "area glossy"},
                      MisCase{BidirLight::area_and_infinite, BidirObject::glass, "infinite glass"},
                      MisCase{BidirLight::distant, BidirObject::diffuse, "distant diffuse"},
                      MisCase{BidirLight::distant, BidirObject::glass, "distant glass"},
                      MisCase{BidirLight::area, BidirObject::diffuse, "sky diffuse", Sky::constant},
                      MisCase{BidirLight::area, BidirObject::glass, "sky glass", Sky::constant},
                      MisCase{BidirLight::area, BidirObject::glossy, "sky map glossy", Sky::image}),
    [](const auto& info) { return test::name_part(info.param.label); });

// Long paths do not overflow: a path of 200 vertices with densities spanning 1e±150 gives
// finite weights that sum to 1.
TEST(BdptMisWeights, LongPathsStayFinite) {
  std::vector<MisVertex> v(200);
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].pdf_light = std::pow(10.0, double(int(i % 7) - 3) * 50.0);
    v[i].pdf_camera = std::pow(10.0, double(int(i % 5) - 2) * 60.0);
    v[i].delta = i % 11 == 5;
  }
  MisPath m;
  m.vertices = v;
  m.pdf_origin = 1e-3;
  m.pdf_nee = 1e5;
  for (const auto h : {mc::mis::balance(), mc::mis::power(2.0)}) {
    double sum = 0.0;
    for (int s = 0; s < 200; ++s) {
      const double w = render::bdpt::strategy_weight(m, s, h);
      ASSERT_TRUE(std::isfinite(w) && w >= 0.0 && w <= 1.0) << s;
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace ruleta::test
