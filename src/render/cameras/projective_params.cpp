// The parameters pbrt-v4's CameraBase and ProjectiveCamera read for every projective camera.
#include <algorithm>
#include <cmath>
#include <string>

#include "render/cameras/camera_factory.h"
#include "render/factory_support.h"

namespace ruleta::render {

namespace {
// A finite number of the parameter `name` (its default when absent); ParseError at it otherwise.
double finite_float(const io::ParamSet& ps, const char* name, double fallback) {
  const double v = ps.get_float(name, fallback);
  if (!std::isfinite(v))
    throw io::ParseError(ps.find(name)->loc, std::string(name) + " must be finite");
  return v;
}

// Below this a lens's area π r² leaves the range of normal doubles (its density 1/L overflows).
constexpr double kMinLensRadius = 1e-100;
// Far beyond any scene, and far from overflow in the ray arithmetic of camera.h.
constexpr double kMaxFocalDistance = 1e30;
}  // namespace

CameraModel projective_camera_model(const CameraContext& ctx, Projection projection) {
  const io::ParamSet& ps = ctx.params;
  CameraModel m;
  m.projection = projection;
  check_traceable(ctx.world_from_camera.point({0, 0, 0}), ctx.loc, "camera: its position");

  m.shutter_open = finite_float(ps, "shutteropen", 0.0);
  m.shutter_close = finite_float(ps, "shutterclose", 1.0);
  if (!(m.shutter_close - m.shutter_open > 0.0))
    throw io::ParseError(ctx.loc,
                         "the shutter times imply that the shutter does not open (shutterclose " +
                             format_number(m.shutter_close) + " is not after shutteropen " +
                             format_number(m.shutter_open) + ")");

  m.lens_radius = finite_float(ps, "lensradius", 0.0);
  if (m.lens_radius != 0.0 && !(m.lens_radius >= kMinLensRadius))
    throw io::ParseError(ps.find("lensradius")->loc,
                         "lensradius must be 0 (a pinhole) or at least 1e-100");
  m.focal_distance = finite_float(ps, "focaldistance", 1e6);
  if (!(m.focal_distance > 0.0 && m.focal_distance <= kMaxFocalDistance))
    throw io::ParseError(ps.find("focaldistance")->loc, "focaldistance must lie in (0, 1e30]");

  const double frame = finite_float(ps, "frameaspectratio", double(ctx.width) / double(ctx.height));
  if (!(frame > 0.0))
    throw io::ParseError(ps.find("frameaspectratio")->loc, "frameaspectratio must be positive");
  ScreenWindow s = default_screen_window(frame);
  if (const io::Param* p = ps.find("screenwindow")) {
    const std::vector<double> v = ps.get_floats("screenwindow");
    if (v.size() != 4)
      throw io::ParseError(
          p->loc, "screenwindow needs four values (x0 x1 y0 y1), got " + std::to_string(v.size()));
    for (double x : v)
      if (!(std::abs(x) <= kMaxCoordinate))
        throw io::ParseError(p->loc, "screenwindow values must be finite and at most 1e15");
    if (v[0] == v[1] || v[2] == v[3])
      throw io::ParseError(p->loc, "screenwindow is empty (x0 = x1 or y0 = y1)");
    s = {v[0], v[1], v[2], v[3]};
  }
  m.screen = s;

  // Ray origins: the lens disk, and for an orthographic camera the screen window around it.
  double reach = m.lens_radius;
  if (projection == Projection::orthographic)
    reach += std::max({std::abs(s.x0), std::abs(s.x1), std::abs(s.y0), std::abs(s.y1)});
  if (reach > 0.0)
    for (double sx : {-reach, reach})
      for (double sy : {-reach, reach})
        check_traceable(ctx.world_from_camera.point({sx, sy, 0.0}), ctx.loc,
                        projection == Projection::orthographic
                            ? "camera: a corner of its screen window or lens"
                            : "camera: the rim of its lens");
  return m;
}

}  // namespace ruleta::render
