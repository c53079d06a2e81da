// Spectra → RGB (render/spectra/spectrum.h) and the spectral parameters of the scene route
// (spectrum_params.h). Deterministic checks, no sampling:
// - the CIE 1931 tables: their sums and peaks as CIE publishes them, and smoothness (a mistyped
//   digit between the 5 nm samples shows as a spike in the second differences);
// - the colour space: D65's chromaticity is sRGB's white, the matrix is IEC 61966-2-1's, D65
//   renders as (1, 1, 1), standard illuminants land on their CIE chromaticities;
// - blackbody: 6500 K is white-ish, and every temperature's chromaticity lies on the Planckian
//   locus (Kim et al.'s cubic-spline formula);
// - metal-Ag: a smooth conductor plate built from the named spectra reflects, per channel, what
//   pbrt-v4's spectral render gives under a white (D65) light — the spectral Fresnel
//   reflectance of the tabulated η(λ), k(λ) integrated against D65 and the CMFs;
// - named and sampled spectra through the parser: an unknown name is a located error with the
//   closest name, pbrt-v4 names Ruleta lacks are unsupported;
// - brass (metal-CuZn): pbrt-v4's table, its RGB conversion recomputed by hand, its colour.
#include "render/spectra/spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "render/materials/conductor.h"
#include "render/materials/fresnel.h"
#include "render/render_scene_util.h"
#include "render/spectra/spectral_data.h"

namespace ruleta::test {
namespace {

using render::Rgb;
namespace sp = render::spectra;

double chromaticity_x(const sp::Xyz& c) { return c.x / (c.x + c.y + c.z); }
double chromaticity_y(const sp::Xyz& c) { return c.y / (c.x + c.y + c.z); }

sp::Xyz named_xyz(const char* name) {
  const auto s = sp::find_named_spectrum(name);
  EXPECT_TRUE(s) << name;
  return sp::spectrum_to_xyz([&](double nm) { return (*s->spectrum)(nm); });
}

TEST(Spectra, ColourMatchingFunctionsAreCie1931) {
  double sx = 0, sy = 0, sz = 0;
  for (int i = 0; i < sp::kCieSamples; ++i) {
    sx += sp::kCieX[i];
    sy += sp::kCieY[i];
    sz += sp::kCieZ[i];
  }
  // The 1 nm sums of the CIE table (CIE 015:2018: 106.865, 106.857, 106.892).
  EXPECT_NEAR(sx, 106.865469, 1e-5);
  EXPECT_NEAR(sy, 106.856980, 1e-5);
  EXPECT_NEAR(sz, 106.892251, 1e-5);
  EXPECT_EQ(sp::kCieY[555 - sp::kCieFirstNm], 1.0);  // ȳ peaks at 555 nm
  EXPECT_NEAR(sp::kCieX[599 - sp::kCieFirstNm], 1.0629096, 1e-12);
  EXPECT_NEAR(sp::kCieZ[446 - sp::kCieFirstNm], 1.7829682, 1e-12);
  // Smooth: the fourth differences of the CIE's 1 nm table stay below 2.05e-3 (its kinks at
  // the 5 nm knots); a value mistyped by δ adds 6δ, so δ ≥ 5e-4 shows.
  for (const double* f : {sp::kCieX, sp::kCieY, sp::kCieZ})
    for (int i = 2; i + 2 < sp::kCieSamples; ++i)
      EXPECT_LT(std::abs(f[i - 2] - 4 * f[i - 1] + 6 * f[i] - 4 * f[i + 1] + f[i + 2]), 3e-3)
          << "at " << 360 + i << " nm";
}

TEST(Spectra, SrgbFromD65AndStandardIlluminants) {
  EXPECT_NEAR(sp::white_x(), 0.3127, 1e-4);
  EXPECT_NEAR(sp::white_y(), 0.3290, 1e-4);
  // XYZ → sRGB of IEC 61966-2-1 (4 decimals).
  const Rgb r = sp::xyz_to_linear_srgb({1, 0, 0}), g = sp::xyz_to_linear_srgb({0, 1, 0}),
            b = sp::xyz_to_linear_srgb({0, 0, 1});
  const double iec[3][3] = {
      {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[i], iec[i][0], 1e-3);
    EXPECT_NEAR(g[i], iec[i][1], 1e-3);
    EXPECT_NEAR(b[i], iec[i][2], 1e-3);
  }
  const auto d65 = sp::find_named_spectrum("stdillum-D65");
  const Rgb white = sp::illuminant_to_rgb([&](double nm) { return (*d65->spectrum)(nm); });
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], 1.0, 1e-12);
  // CIE 015:2018: chromaticities of A, F2 and F11 (2° observer); ACES's white point. pbrt-v4's
  // stdillum-D50 table is not CIE D50 (0.34567, 0.35850): above 560 nm it falls 10–13 % short
  // of the CIE daylight series; Ruleta keeps pbrt-v4's numbers, whose chromaticity is this.
  const struct {
    const char* name;
    double x, y;
  } cie[] = {{"stdillum-A", 0.44757, 0.40745},
             {"stdillum-F2", 0.37208, 0.37529},
             {"stdillum-F11", 0.38052, 0.37713},
             {"illum-acesD60", 0.32168, 0.33767},
             {"stdillum-D50", 0.33681, 0.35798}};
  for (const auto& c : cie) {
    const sp::Xyz v = named_xyz(c.name);
    EXPECT_NEAR(chromaticity_x(v), c.x, 5e-4) << c.name;
    EXPECT_NEAR(chromaticity_y(v), c.y, 5e-4) << c.name;
  }
}

// The Planckian locus by Kim, Kang, Song and Lee's cubic splines (US patent 7,024,034; 1667 K
// to 25000 K).
std::pair<double, double> planckian_locus(double t) {
  const double x =
      t <= 4000 ? -0.2661239e9 / (t * t * t) - 0.2343589e6 / (t * t) + 0.8776956e3 / t + 0.179910
                : -3.0258469e9 / (t * t * t) + 2.1070379e6 / (t * t) + 0.2226347e3 / t + 0.240390;
  const double y =
      t <= 2222   ? -1.1063814 * x * x * x - 1.34811020 * x * x + 2.18555832 * x - 0.20219683
      : t <= 4000 ? -0.9549476 * x * x * x - 1.37418593 * x * x + 2.09137015 * x - 0.16748867
                  : 3.0817580 * x * x * x - 5.87338670 * x * x + 3.75112997 * x - 0.37001483;
  return {x, y};
}

TEST(Spectra, BlackbodyIsOnThePlanckianLocusAndWhiteAt6500K) {
  double worst = 0.0;
  for (double t : {2000.0, 2700.0, 3500.0, 4500.0, 5500.0, 6500.0, 8000.0, 12000.0, 20000.0}) {
    const sp::Xyz c = sp::spectrum_to_xyz([t](double nm) { return sp::planck(nm, t); });
    const auto [x, y] = planckian_locus(t);
    worst = std::max({worst, std::abs(chromaticity_x(c) - x), std::abs(chromaticity_y(c) - y)});
    EXPECT_NEAR(chromaticity_x(c), x, 1e-3) << t << " K";
    EXPECT_NEAR(chromaticity_y(c), y, 1e-3) << t << " K";
  }
  std::printf("[ blackbody ] largest distance to the Planckian locus formula: %.2e\n", worst);
  const Rgb w = sp::illuminant_to_rgb([](double nm) { return sp::normalized_blackbody(nm, 6500); });
  std::printf("[ blackbody ] 6500 K at unit luminance: (%.4f, %.4f, %.4f)\n", w.r, w.g, w.b);
  // Y = 1 exactly; Rgb::luminance's rounded Rec. 709 weights differ from the matrix's Y row by
  // < 1e-4.
  EXPECT_NEAR(sp::linear_srgb_to_xyz(w).y, 1.0, 1e-12);
  EXPECT_NEAR(w.luminance(), 1.0, 1e-4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(w[c], 1.0, 0.05);
  // Normalised to peak 1 at Wien's wavelength.
  EXPECT_NEAR(sp::normalized_blackbody(2.8977721e6 / 6500, 6500), 1.0, 1e-12);
  EXPECT_LT(sp::normalized_blackbody(400, 6500), 1.0);
}

// The plate's RGB reflectance against pbrt-v4's spectral answer, from the tabulated η(λ), k(λ).
TEST(Spectra, MetalAgPlateMatchesTheSpectralFresnelReflectance) {
  const std::string text =
      "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
      "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n"
      "LightSource \"infinite\" \"rgb L\" [ 1 1 1 ]\n"
      "Material \"conductor\" \"spectrum eta\" \"metal-Ag-eta\" \"spectrum k\" \"metal-Ag-k\"\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
  const auto scene = scene_from_text(text);
  const render::Material* conductor = nullptr;
  for (const auto& m : scene->materials)
    if (std::string(m->name()) == "conductor") conductor = m.get();
  ASSERT_TRUE(conductor);
  const render::Bsdf& bsdf =
      static_cast<const render::ConductorMaterial*>(conductor)->constant_bsdf();
  ASSERT_TRUE(bsdf.is_specular());
  const auto eta = sp::find_named_spectrum("metal-Ag-eta"),
             k = sp::find_named_spectrum("metal-Ag-k");
  double worst = 0.0;
  for (double cos_i : {1.0, 0.8, 0.5, 0.2, 0.05}) {
    const render::Vec3 wo{std::sqrt(1 - cos_i * cos_i), 0.0, cos_i};
    const auto s = bsdf.sample(wo, 0.5, {0.5, 0.5}, render::TransportMode::radiance);
    ASSERT_TRUE(s);
    const Rgb spectral = sp::albedo_to_rgb([&](double nm) {
      return render::fresnel_complex(
          cos_i, std::complex<double>(eta->spectrum->clamped(nm), k->spectrum->clamped(nm)));
    });
    std::printf("[ metal-Ag ] cos %.2f: RGB (%.5f, %.5f, %.5f), spectral (%.5f, %.5f, %.5f)\n",
                cos_i, s->weight.r, s->weight.g, s->weight.b, spectral.r, spectral.g, spectral.b);
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(s->weight[c] - spectral[c]));
      EXPECT_NEAR(s->weight[c], spectral[c], 2e-3) << "cos " << cos_i << " channel " << c;
    }
  }
  std::printf("[ metal-Ag ] largest difference: %.5f\n", worst);
}

std::string material_scene(const std::string& material) {
  return "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\"\n"
         "Film \"rgb\" \"integer xresolution\" [ 4 ] \"integer yresolution\" [ 4 ]\nWorldBegin\n"
         "LightSource \"point\" \"rgb I\" [ 1 1 1 ]\n" +
         material + "\nShape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  0 1 0 ]\n";
}

std::string build_error(const std::string& text, std::string* unsupported = nullptr) {
  try {
    render::BuildOptions b;
    b.diag = [&](const io::SourceLocation&, const std::string& m) {
      if (unsupported) *unsupported += m + "\n";
    };
    render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), b);
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Spectra, NamedSpectraThroughTheParser) {
  // Unknown: located, with the closest name.
  const std::string e = build_error(material_scene(
      "Material \"conductor\" \"spectrum eta\" \"metal-Ag-etta\" \"spectrum k\" \"metal-Ag-k\""));
  EXPECT_NE(e.find("test.pbrt:6:22"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown named spectrum 'metal-Ag-etta' (did you mean 'metal-Ag-eta'?)"),
            std::string::npos)
      << e;
  // A pbrt-v4 camera curve: unsupported, grey.
  std::string said;
  EXPECT_EQ(
      build_error(material_scene("Material \"conductor\" \"spectrum eta\" \"canon_eos_5d_r\""),
                  &said),
      "");
  EXPECT_NE(said.find("canon_eos_5d_r"), std::string::npos) << said;
  // Every named spectrum builds where pbrt-v4 scenes use it.
  for (const std::string& name : sp::named_spectrum_names()) {
    const bool k = name.size() > 2 && name.compare(name.size() - 2, 2, "-k") == 0;
    const std::string material =
        name.rfind("metal-", 0) == 0
            ? (k ? "Material \"conductor\" \"spectrum k\" \"" + name + "\""
                 : "Material \"conductor\" \"spectrum eta\" \"" + name + "\"")
        : name.rfind("glass-", 0) == 0
            ? "Material \"dielectric\" \"spectrum eta\" \"" + name + "\""
            : "AreaLightSource \"diffuse\" \"spectrum L\" \"" + name + "\"";
    EXPECT_EQ(build_error(material_scene(material)), "") << name;
  }
  // A glass's η is the luminance-weighted mean of its dispersion (BK7: n_d = 1.5168 at 588 nm,
  // 1.5185 at 555 nm).
  const auto bk7 = sp::find_named_spectrum("glass-BK7");
  const double eta =
      sp::unbounded_to_rgb([&](double nm) { return bk7->spectrum->clamped(nm); }).luminance();
  EXPECT_NEAR(eta, 1.5184, 2e-4);
  // A sampled spectrum: equal energy, the illuminant E, at unit luminance.
  const Rgb e_rgb = sp::illuminant_to_rgb([](double) { return 1.0; });
  const sp::Xyz e_xyz = sp::linear_srgb_to_xyz(e_rgb);
  EXPECT_NEAR(chromaticity_x(e_xyz), 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(chromaticity_y(e_xyz), 1.0 / 3.0, 1e-3);
  EXPECT_EQ(build_error(material_scene(
                "Material \"diffuse\" \"spectrum reflectance\" [ 300 0.5  800 0.5 ]")),
            "");
  EXPECT_NE(build_error(material_scene(
                            "Material \"diffuse\" \"spectrum reflectance\" [ 500 0.5  400 0.5 ]"))
                .find("wavelengths of a sampled spectrum must increase"),
            std::string::npos);
  EXPECT_NE(build_error(material_scene("Material \"diffuse\" \"blackbody reflectance\" [ -5 ]"))
                .find("temperature above 0 K"),
            std::string::npos);
}

// pbrt-v4's brass ("metal-CuZn-eta", "metal-CuZn-k"): its table, converted to RGB as the
// documented functional Σ_λ w_c(λ) s(λ) (w_c = (M·(x̄, ȳ, z̄))_c D65 / Σ ȳ D65, 360-830 nm),
// recomputed here from the raw 10 nm table with this test's own interpolation; the RGB η, k
// give a brass-coloured (yellow) normal-incidence reflectance, as the spectral Fresnel
// reflectance of the table is (measured: RGB (0.892, 0.781, 0.412), spectral (0.910, 0.778,
// 0.423)); a scene reads both names with no unsupported-feature note.
TEST(Spectra, BrassIsPbrtV4sCuZnTable) {
  const auto eta = sp::find_named_spectrum("metal-CuZn-eta");
  const auto k = sp::find_named_spectrum("metal-CuZn-k");
  ASSERT_TRUE(eta && k);
  // pbrt-v4's samples, every 10 nm from 290 to 890 nm, linear in between.
  EXPECT_DOUBLE_EQ((*eta->spectrum)(290), 1.358);
  EXPECT_DOUBLE_EQ((*eta->spectrum)(555), 0.5 * (0.527 + 0.505));
  EXPECT_DOUBLE_EQ((*k->spectrum)(700), 4.106);
  EXPECT_DOUBLE_EQ((*k->spectrum)(890), 5.575);
  EXPECT_DOUBLE_EQ(k->spectrum->clamped(950), 5.575);
  const auto table_at = [](const double* t, double nm) {
    const int i = std::clamp(int((nm - 290.0) / 10.0), 0, sp::kCuZnSamples - 2);
    const double f = (nm - t[2 * i]) / (t[2 * i + 2] - t[2 * i]);
    return (1 - f) * t[2 * i + 1] + f * t[2 * i + 3];
  };
  const auto d65 = sp::find_named_spectrum("stdillum-D65");
  const auto by_hand = [&](const double* t) {
    double x = 0, y = 0, z = 0, n = 0;
    for (int nm = sp::kCieFirstNm; nm <= sp::kCieLastNm; ++nm) {
      const int i = nm - sp::kCieFirstNm;
      const double w = (*d65->spectrum)(nm), v = table_at(t, nm);
      x += sp::kCieX[i] * w * v;
      y += sp::kCieY[i] * w * v;
      z += sp::kCieZ[i] * w * v;
      n += sp::kCieY[i] * w;
    }
    return sp::xyz_to_linear_srgb({x / n, y / n, z / n});
  };
  const Rgb e = sp::unbounded_to_rgb([&](double nm) { return eta->spectrum->clamped(nm); });
  const Rgb kk = sp::unbounded_to_rgb([&](double nm) { return k->spectrum->clamped(nm); });
  const Rgb e_hand = by_hand(sp::kCuZn_Eta), k_hand = by_hand(sp::kCuZn_K);
  std::printf("[ brass ] eta (%.5f, %.5f, %.5f), k (%.5f, %.5f, %.5f)\n", e.r, e.g, e.b, kk.r, kk.g,
              kk.b);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(e[c], e_hand[c], 1e-12) << c;
    EXPECT_NEAR(kk[c], k_hand[c], 1e-12) << c;
  }
  const Rgb F = render::fresnel_conductor(1.0, e, kk);
  const Rgb spectral = sp::albedo_to_rgb([&](double nm) {
    return render::fresnel_complex(1.0, {eta->spectrum->clamped(nm), k->spectrum->clamped(nm)});
  });
  std::printf("[ brass ] F(0) RGB (%.5f, %.5f, %.5f), spectral (%.5f, %.5f, %.5f)\n", F.r, F.g, F.b,
              spectral.r, spectral.g, spectral.b);
  // Brass: yellow — red above green above blue — in the RGB reflectance and in the spectral one
  // alike, and less red than copper's 0.955.
  for (const Rgb& r : {F, spectral}) {
    EXPECT_GT(r.r, r.g);
    EXPECT_GT(r.g, r.b + 0.1);
  }
  EXPECT_LT(F.r, render::fresnel_conductor(1.0, render::ConductorMaterial::copper_eta(),
                                           render::ConductorMaterial::copper_k())
                     .r);
  std::string said;
  EXPECT_EQ(build_error(material_scene("Material \"conductor\" \"spectrum eta\" "
                                       "\"metal-CuZn-eta\" \"spectrum k\" \"metal-CuZn-k\""),
                        &said),
            "");
  EXPECT_EQ(said, "");
}

}  // namespace
}  // namespace ruleta::test
