// The scene route of the cameras and the film's exposure: every pbrt-v4 parameter of the
// perspective and orthographic cameras is read (none reported unused) with pbrt-v4's defaults,
// impossible values are errors at their location, the stand-in cameras are reported, light
// tracing and BDPT refuse an orthographic camera with a located error, and the film's iso,
// shutter times, white balance and sensor scale the image as pbrt-v4's rgb film does (iso 200 is
// exactly twice iso 100, to the bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "render/render_scene_util.h"

namespace ruleta::test {
namespace {

struct Built {
  std::unique_ptr<render::Scene> scene;
  std::vector<std::string> warnings;  // "line:column message"
};

Built build(const std::string& text) {
  Built b;
  render::BuildOptions o;
  o.diag = [&](const io::SourceLocation& loc, const std::string& m) {
    b.warnings.push_back(std::to_string(loc.line) + ":" + std::to_string(loc.column) + " " + m);
  };
  b.scene = render::build_scene(io::parse_pbrt_string(text, "test.pbrt", "."), o);
  return b;
}

std::string build_error(const std::string& text) {
  try {
    build(text);
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::string& where, const std::string& message) {
  const std::string what = build_error(text);
  EXPECT_EQ(what.rfind("test.pbrt:" + where + ": ", 0), 0u) << message << ": " << what;
  EXPECT_NE(what.find(message), std::string::npos) << message << ": " << what;
}

// Line 1 LookAt, line 2 the camera, line 3 the film, line 4 WorldBegin; a lit diffuse quad.
std::string scene_with(const std::string& camera, const std::string& film = "") {
  return "LookAt 0 0 -4  0 0 0  0 1 0\n" + camera +
         "\nFilm \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 6 ] " + film +
         "\nWorldBegin\n"
         "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [ 2 2 2 ]\n"
         "Shape \"trianglemesh\" \"point3 P\" [ -1 2 -1  1 2 -1  1 2 1  -1 2 1 ] "
         "\"integer indices\" [ 0 1 2 0 2 3 ]\nAttributeEnd\n"
         "Material \"diffuse\" \"rgb reflectance\" [ 0.6 0.5 0.4 ]\n"
         "Shape \"trianglemesh\" \"point3 P\" [ -2 -2 1  2 -2 1  2 2 1  -2 2 1 ] "
         "\"integer indices\" [ 0 1 2 0 2 3 ]\n";
}

const std::string kProjective =
    "\"float lensradius\" [ 0.1 ] \"float focaldistance\" [ 3.5 ] "
    "\"float frameaspectratio\" [ 1.5 ] \"float screenwindow\" [ -1.5 1.5 -0.8 1.2 ] "
    "\"float shutteropen\" [ 0.25 ] \"float shutterclose\" [ 2.25 ]";

TEST(CameraScene, EveryProjectiveParameterIsRead) {
  const Built p = build(scene_with("Camera \"perspective\" \"float fov\" [ 30 ] " + kProjective));
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
  const render::Camera& cam = *p.scene->camera;
  EXPECT_EQ(cam.projection(), render::Projection::perspective);
  EXPECT_EQ(cam.lens_radius(), 0.1);
  EXPECT_EQ(cam.focal_distance(), 3.5);
  EXPECT_EQ(cam.exposure_time(), 2.0);
  const double t = std::tan(15.0 * render::kPi / 180.0);
  EXPECT_NEAR(cam.image_plane_area(), 3.0 * 2.0 * t * t, 1e-12);  // the screen window's
  // The film's imaging ratio takes the exposure time: 2 · 100/100.
  EXPECT_EQ(p.scene->sensor.imaging_ratio(), 2.0);

  const Built o = build(scene_with("Camera \"orthographic\" " + kProjective));
  EXPECT_TRUE(o.warnings.empty()) << o.warnings.front();
  EXPECT_EQ(o.scene->camera->projection(), render::Projection::orthographic);
  // pbrt-v4's orthographic camera has no field of view: "fov" is reported unused.
  const Built f = build(scene_with("Camera \"orthographic\" \"float fov\" [ 30 ]"));
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0].rfind("2:23 unknown parameter 'fov' (float) for camera", 0), 0u)
      << f.warnings[0];
}

TEST(CameraScene, DefaultsArePbrtV4s) {
  const Built b = build(scene_with("Camera \"perspective\""));
  const render::Camera& cam = *b.scene->camera;
  EXPECT_FALSE(cam.has_lens());
  EXPECT_EQ(cam.focal_distance(), 1e6);
  EXPECT_EQ(cam.exposure_time(), 1.0);
  EXPECT_NEAR(cam.image_plane_area(), 4.0 * 4.0 / 3.0, 1e-12);  // fov 90°, [−4/3, 4/3] × [−1, 1]
  EXPECT_TRUE(b.scene->sensor.is_identity());
  // An explicit pinhole is the same camera.
  const Built zero = build(scene_with("Camera \"perspective\" \"float lensradius\" [ 0 ]"));
  EXPECT_FALSE(zero.scene->camera->has_lens());
}

TEST(CameraScene, RealisticAndSphericalAreReportedStandIns) {
  for (const char* type : {"realistic", "spherical"}) {
    const Built b = build(scene_with(std::string("Camera \"") + type + "\""));
    ASSERT_EQ(b.warnings.size(), 1u) << type;
    EXPECT_EQ(b.warnings[0],
              std::string("2:1 camera '") + type + "' is rendered as a perspective camera");
    EXPECT_EQ(b.scene->camera->projection(), render::Projection::perspective);
  }
}

TEST(CameraScene, ImpossibleValuesAreLocatedErrors) {
  struct Case {
    const char* camera;  // parameters after the type, line 2
    const char* film;    // parameters after the resolution, line 3
    const char* where;
    const char* message;
  };
  const std::string p = "Camera \"perspective\" ", o = "Camera \"orthographic\" ";
  const Case cases[] = {
      {"\"float lensradius\" [ -0.5 ]", "", "2:22",
       "lensradius must be 0 (a pinhole) or at least 1e-100"},
      {"\"float focaldistance\" [ 0 ]", "", "2:22", "focaldistance must lie in (0, 1e30]"},
      {"\"float screenwindow\" [ -1 1 0 ]", "", "2:22",
       "screenwindow needs four values (x0 x1 y0 y1), got 3"},
      {"\"float screenwindow\" [ 1 1 0 1 ]", "", "2:22", "screenwindow is empty"},
      {"\"float shutteropen\" [ 2 ] \"float shutterclose\" [ 1 ]", "", "2:1",
       "the shutter times imply that the shutter does not open"},
      {"\"float fov\" [ 180 ]", "", "2:22", "fov must lie in (0, 180)"},
      {"\"float fov\" [ 1e-150 ]", "", "2:1",
       "camera: the image spans too small or too large a field of view"},
      {"\"float lensradius\" [ 1e16 ]", "", "2:1", "camera: the rim of its lens lies at"},
      {"", "\"float iso\" [ 0 ]", "3:68", "iso must lie in (0, 1e30]"},
      {"", "\"float whitebalance\" [ -10 ]", "3:68", "whitebalance must be 0 (none)"},
  };
  for (const Case& c : cases) expect_error(scene_with(p + c.camera, c.film), c.where, c.message);
  expect_error(scene_with(o + "\"float frameaspectratio\" [ -1 ]"), "2:23",
               "frameaspectratio must be positive");
  expect_error(
      scene_with(o + "\"float screenwindow\" [ -1e15 1e15 -1 1 ] \"float lensradius\" [ 10 ]"),
      "2:1", "camera: a corner of its screen window or lens lies at");
}

TEST(CameraScene, OrthographicCamerasRefuseLightTracingAndBdpt) {
  const Built b = build(scene_with("Camera \"orthographic\""));
  for (const char* name : {"lighttracer", "lightpath", "bdpt"}) {
    try {
      render::make_integrator(name, *b.scene, {});
      ADD_FAILURE() << name << " accepted an orthographic camera";
    } catch (const io::ParseError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("test.pbrt:2:1: integrator '", 0), 0u) << what;
      EXPECT_NE(what.find("perspective camera only"), std::string::npos) << what;
    }
  }
  for (const char* name : {"path", "randomwalk"}) {
    const auto r = render_scene(*b.scene, name, 2, {});
    EXPECT_GT(region_mean(*r.film, 0, 0, 8, 6).mean, 0.0) << name;
  }
}

std::vector<float> image_of(const std::string& text, const char* integrator) {
  const Built b = build(text);
  return render_scene(*b.scene, integrator, 3, {}, 11).film->image();
}

TEST(FilmExposure, IsoAndShutterScaleTheImageExactly) {
  for (const char* integrator : {"path", "lighttracer"}) {
    const auto base = image_of(scene_with("Camera \"perspective\""), integrator);
    const auto iso200 =
        image_of(scene_with("Camera \"perspective\"", "\"float iso\" [ 200 ]"), integrator);
    ASSERT_EQ(base.size(), iso200.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i) {
      EXPECT_EQ(iso200[i], 2.0f * base[i]) << integrator << " value " << i;
      sum += base[i];
    }
    EXPECT_GT(sum, 0.0) << "a black image would pass vacuously";
    // Exposure time 4 at iso 25: an imaging ratio of exactly 1, the default image.
    const auto same = image_of(scene_with("Camera \"perspective\" \"float shutteropen\" [ 1 ] "
                                          "\"float shutterclose\" [ 5 ]",
                                          "\"float iso\" [ 25 ]"),
                               integrator);
    EXPECT_EQ(same, base) << integrator;
  }
}

TEST(FilmExposure, WhiteBalanceAndSensor) {
  const auto base = image_of(scene_with("Camera \"perspective\""), "path");
  const auto d65 =
      image_of(scene_with("Camera \"perspective\"", "\"float whitebalance\" [ 6504 ]"), "path");
  const auto warm =
      image_of(scene_with("Camera \"perspective\"", "\"float whitebalance\" [ 3200 ]"), "path");
  // The matrix is the identity to 5.8e-4 per entry (sensor_test), so no channel moves by more
  // than 3 · 5.8e-4 < 2e-3 of its pixel's largest channel.
  double worst = 0.0, base_r = 0.0, base_b = 0.0, warm_r = 0.0, warm_b = 0.0;
  for (std::size_t i = 0; i < base.size(); i += 3) {
    const double m = std::max({base[i], base[i + 1], base[i + 2]});
    for (int c = 0; c < 3; ++c)
      if (m > 0) worst = std::max(worst, std::abs(d65[i + c] - base[i + c]) / m);
    base_r += base[i], base_b += base[i + 2], warm_r += warm[i], warm_b += warm[i + 2];
  }
  EXPECT_LT(worst, 2e-3);
  // Balancing for a warm (3200 K) illuminant makes the image bluer.
  EXPECT_LT(warm_r / warm_b, 0.8 * base_r / base_b);

  const Built s =
      build(scene_with("Camera \"perspective\"", "\"string sensor\" [ \"canon_eos_5d\" ]"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].rfind("3:68 sensor 'canon_eos_5d' is rendered as the CIE 1931", 0), 0u)
      << s.warnings[0];
  const Built cold = build(scene_with("Camera \"perspective\"", "\"float whitebalance\" [ 1000 ]"));
  ASSERT_EQ(cold.warnings.size(), 1u);
  EXPECT_NE(cold.warnings[0].find("whitebalance below 1666 K"), std::string::npos);
}

}  // namespace
}  // namespace ruleta::test
