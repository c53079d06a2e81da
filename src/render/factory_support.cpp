#include "render/factory_support.h"

#include <cmath>
#include <cstdio>

namespace ruleta::render {

bool traceable(Vec3 p) {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate &&
         std::abs(p.z) <= kMaxCoordinate;
}

io::ParseError untraceable(Vec3 p, const io::SourceLocation& loc, const std::string& what) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                " lies at (%g, %g, %g) in world space, outside the range rays can be traced in "
                "(|x|, |y|, |z| <= %g)",
                p.x, p.y, p.z, kMaxCoordinate);
  return io::ParseError(loc, what + buf);
}

void check_traceable(Vec3 p, const io::SourceLocation& loc, const std::string& what) {
  if (!traceable(p)) throw untraceable(p, loc, what);
}

Transform affine(const io::Matrix4& m, const io::SourceLocation& loc, const char* what) {
  if (std::abs(m.m[3][0]) + std::abs(m.m[3][1]) + std::abs(m.m[3][2]) > 1e-9 ||
      std::abs(m.m[3][3] - 1.0) > 1e-9)
    throw io::ParseError(loc, std::string(what) + ": projective transforms are not supported");
  Transform t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) t.m[i][j] = m.m[i][j];
  return t;
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace ruleta::render
