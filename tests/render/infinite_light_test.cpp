// InfiniteLight: the equal-area map (orientation, inversion, area preservation), constant and
// image-based (lat-long 2:1, equal-area 1:1) lights: sample_li against pdf_li_escaped by
// chi-square, escaped radiance = the pixel the direction falls in, sample_le against pdf_le,
// power against a Monte Carlo estimate of π r² ∫ L dω.
// False-alarm rate: each chi-square test case α = 1e-6 (Šidák over its subtests); the power
// z-test at 5σ (5.7e-7).
#include <gtest/gtest.h>

#include <cmath>

#include "mc/accumulator.h"
#include "mc/rng.h"
#include "mc/warps.h"
#include "render/lights/infinite.h"
#include "support/chi_square.h"

namespace ruleta::test {
namespace {

using render::Frame;
using render::InfiniteLight;
using render::Ray;
using render::Rgb;

TEST(EqualAreaMap, OrientationAndRoundTrip) {
  const Vec3 up = render::equal_area_square_to_sphere({0.5, 0.5});
  EXPECT_NEAR(up.z, 1.0, 1e-15);
  const Vec3 down = render::equal_area_square_to_sphere({0.0, 0.0});
  EXPECT_NEAR(down.z, -1.0, 1e-15);
  const Vec3 side = render::equal_area_square_to_sphere({1.0, 0.5});  // diamond's right tip: +x
  EXPECT_NEAR(side.x, 1.0, 1e-12);
  mc::RandomStream rng(1, 0);
  for (int i = 0; i < 20000; ++i) {
    const Vec2 u{rng.uniform(), rng.uniform()};
    const Vec3 w = render::equal_area_square_to_sphere(u);
    EXPECT_NEAR(length(w), 1.0, 1e-12);
    const Vec2 back = render::equal_area_sphere_to_square(w);
    EXPECT_NEAR(back.x, u.x, 1e-9);
    EXPECT_NEAR(back.y, u.y, 1e-9);
  }
}

TEST(EqualAreaMap, PreservesArea) {
  const auto r = chi_square_test(
      SphereDomain(20, 40), [](Vec2 u) { return render::equal_area_square_to_sphere(u); },
      [](Vec3 w) { return mc::uniform_sphere_pdf_solid_angle(w); });
  EXPECT_TRUE(r.passed()) << r.report();
}

io::Image test_image(int w, int h) {
  io::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(3u * w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double fx = (x + 0.5) / w, fy = (y + 0.5) / h;
      const double spot = std::exp(-((fx - 0.3) * (fx - 0.3) + (fy - 0.6) * (fy - 0.6)) / 0.005);
      img.at(x, y, 0) = static_cast<float>(0.1 + 20.0 * spot);
      img.at(x, y, 1) = static_cast<float>(0.2 * fx);
      img.at(x, y, 2) = (x + y) % 7 == 0 ? 0.0f : static_cast<float>(0.5 * fy);
    }
  return img;
}

Frame rotated_frame() {
  const Vec3 n = normalize(Vec3{0.3, -0.5, 0.8});
  return Frame::from_normal(n);
}

// Directions parameterised by the map's own (u, v) square (through the light frame), cut into
// cells aligned with the pixels: the piecewise-constant pdf then has no jump inside a cell, so
// the quadrature is exact and fast. dω = 2π² sin(πv) du dv (lat-long) or 4π du dv (equal-area).
struct MapDomain {
  using Point = Vec3;
  bool lat_long;
  Frame frame;
  std::size_t nx, ny;
  Grid grid() const { return {{0, 0}, {1, 1}, nx, ny}; }
  std::optional<Vec2> parameter(Vec3 w) const {
    if (!(std::abs(length(w) - 1.0) <= 1e-9)) return std::nullopt;
    const Vec3 l = frame.to_local(w);
    if (!lat_long) return render::equal_area_sphere_to_square(l);
    double phi = std::atan2(l.y, l.x);
    if (phi < 0) phi += 2 * render::kPi;
    return Vec2{phi / (2 * render::kPi), std::acos(std::clamp(l.z, -1.0, 1.0)) / render::kPi};
  }
  Vec3 point(Vec2 s) const {
    if (!lat_long) return frame.to_world(render::equal_area_square_to_sphere(s));
    const double t = render::kPi * s.y, p = 2 * render::kPi * s.x;
    return frame.to_world({std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
  }
  double jacobian(Vec2 s) const {
    return lat_long ? 2 * render::kPi * render::kPi * std::sin(render::kPi * s.y) : 4 * render::kPi;
  }
  std::string name() const { return lat_long ? "lat-long map" : "equal-area map"; }
};

template <class Domain>
ChiSquareResult li_test(const InfiniteLight& light, double subtests, const Domain& domain) {
  const render::LightSampleContext ctx{{0.1, 0.2, 0.3}, {}, {}};
  ChiSquareOptions opt;
  opt.subtests = subtests;
  opt.samples = 500'000;
  return chi_square_test(
      domain,
      [&](Vec2 u) -> std::optional<Vec3> {
        const auto s = light.sample_li(ctx, u);
        if (!s) return std::nullopt;
        EXPECT_NEAR(s->pdf_solid_angle, light.pdf_li_escaped(ctx, s->wi),
                    1e-9 * s->pdf_solid_angle);
        return s->wi;
      },
      [&](Vec3 w) { return light.pdf_li_escaped(ctx, w); }, opt, "infinite sample_li");
}

TEST(InfiniteLight, ConstantIsUniform) {
  InfiniteLight light(Rgb{1, 2, 3}, 0.5, rotated_frame());
  light.preprocess({0, 0, 0}, 2.0);
  const auto r = li_test(light, 1, SphereDomain(32, 64));
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_EQ(light.escaped_radiance(Ray{{0, 0, 0}, {0, 1, 0}}).g, 1.0);
  EXPECT_NEAR(light.power().r, 0.5 * 4 * render::kPi * render::kPi * 4.0, 1e-9);
  EXPECT_TRUE(light.is_infinite());
}

TEST(InfiniteLight, ImageMapsSampleLiChiSquare) {
  for (int kind = 0; kind < 2; ++kind) {
    const io::Image img = kind == 0 ? test_image(64, 32) : test_image(32, 32);
    InfiniteLight light(img, 2.0, rotated_frame());
    light.preprocess({0, 0, 0}, 1.0);
    EXPECT_EQ(light.mapping(),
              kind == 0 ? InfiniteLight::Mapping::lat_long : InfiniteLight::Mapping::equal_area);
    const auto r =
        li_test(light, 2,
                MapDomain{kind == 0, rotated_frame(), static_cast<std::size_t>(img.width),
                          static_cast<std::size_t>(img.height)});
    EXPECT_TRUE(r.passed()) << "kind " << kind << "\n" << r.report();
  }
}

TEST(InfiniteLight, LatLongOrientationAndLookup) {
  const io::Image img = test_image(64, 32);
  InfiniteLight light(img, 1.0);
  // Row 0 is +z; column x covers φ ∈ [2πx/w, 2π(x+1)/w) from +x toward +y.
  EXPECT_NEAR(light.radiance_from({0, 0, 1}).r, img.at(0, 0, 0), 1e-6);
  for (int y : {0, 7, 20, 31})
    for (int x : {0, 13, 40, 63}) {
      const double theta = render::kPi * (y + 0.5) / 32, phi = 2 * render::kPi * (x + 0.5) / 64;
      const Vec3 w{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                   std::cos(theta)};
      const Rgb L = light.escaped_radiance(Ray{{5, 5, 5}, w * 3.0});
      EXPECT_NEAR(L.r, img.at(x, y, 0), 1e-6);
      EXPECT_NEAR(L.b, img.at(x, y, 2), 1e-6);
    }
  // The light frame rotates the map: light-space +z goes to the frame's n.
  const Frame f = rotated_frame();
  InfiniteLight rotated(img, 1.0, f);
  EXPECT_NEAR(rotated.radiance_from(f.n).r, img.at(0, 0, 0), 1e-6);
}

TEST(InfiniteLight, EqualAreaLookupMatchesPixels) {
  const io::Image img = test_image(32, 32);
  InfiniteLight light(img, 1.0);
  for (int y : {0, 5, 16, 31})
    for (int x : {0, 9, 16, 31}) {
      const Vec3 w = render::equal_area_square_to_sphere({(x + 0.5) / 32, (y + 0.5) / 32});
      EXPECT_NEAR(light.radiance_from(w).g, img.at(x, y, 1), 1e-6);
    }
}

TEST(InfiniteLight, SampleLeAndPower) {
  const io::Image img = test_image(64, 32);
  InfiniteLight light(img, 1.0, rotated_frame());
  light.preprocess({1, 0, 0}, 2.0);
  // Directions of emitted rays (−w) against pdf_le.
  ChiSquareOptions opt;
  opt.subtests = 2;
  opt.samples = 400'000;
  const auto r = chi_square_test(
      MapDomain{true, rotated_frame(), 64, 32},
      [&](Vec2 u) {
        const auto le = light.sample_le({0.3, 0.6}, u);
        // The origin lies on the disk of radius 2 at distance 2 from the center, facing −d.
        const Vec3 rel = le->ray.o - Vec3{1, 0, 0};
        EXPECT_NEAR(dot(rel, -le->ray.d), 2.0, 1e-9);
        EXPECT_LE(length_squared(rel + le->ray.d * 2.0), 4.0 + 1e-9);
        return -le->ray.d;  // toward the light
      },
      [&](Vec3 w) {
        return light.pdf_le(Ray{{}, -w}, {}).direction;
      },
      opt, "infinite sample_le");
  EXPECT_TRUE(r.passed()) << r.report();
  const auto le = light.sample_le({0.3, 0.6}, {0.2, 0.7});
  EXPECT_NEAR(le->pdf_area, 1.0 / (render::kPi * 4.0), 1e-12);
  EXPECT_NEAR(light.pdf_le(le->ray, {}).direction, le->pdf_direction, 1e-9 * le->pdf_direction);

  // Φ = π r² ∫ L dω: a 5σ z-test against uniform-sphere Monte Carlo.
  for (int c = 0; c < 3; ++c) {
    mc::Accumulator acc;
    mc::RandomStream rng(3, static_cast<std::uint64_t>(c));
    for (int i = 0; i < 400000; ++i) {
      const Vec3 w = mc::square_to_uniform_sphere({rng.uniform(), rng.uniform()});
      acc.add(light.radiance_from(w)[c] * 4.0 * render::kPi * render::kPi * 4.0);
    }
    EXPECT_NEAR(light.power()[c], acc.mean(), 5.0 * acc.standard_error() + 1e-12)
        << "channel " << c;
  }
}

TEST(InfiniteLight, RejectsOtherAspectRatiosAndBlackMaps) {
  EXPECT_THROW(InfiniteLight(test_image(30, 20)), std::invalid_argument);
  io::Image black = test_image(8, 4);
  std::fill(black.rgb.begin(), black.rgb.end(), 0.0f);
  InfiniteLight light(black);
  EXPECT_FALSE(light.sample_li({{0, 0, 0}, {}, {}}, {0.5, 0.5}));
  EXPECT_EQ(light.pdf_li_escaped({{0, 0, 0}, {}, {}}, {0, 0, 1}), 0.0);
  EXPECT_TRUE(light.power().is_black());
}

}  // namespace
}  // namespace ruleta::test
