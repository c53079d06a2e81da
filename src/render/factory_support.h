// What the plugin factories share while they turn a pbrt-v4 description into render objects:
// transforms from the file's matrices, the range of positions Embree can trace, errors of a
// lower layer given the directive's location, and numbers in messages.
#pragma once

#include <stdexcept>
#include <string>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/matrix4.h"
#include "render/geometry.h"
#include "render/transform.h"

namespace ruleta::render {

// Embree traces a ray only if every component of its origin and direction is at most 1.844e18
// (its FLT_LARGE) in magnitude, and asserts otherwise. Rays start at surface, camera and light
// points, and a shadow ray's direction spans up to the scene's diameter, so world positions are
// limited to 1e15 in each coordinate: far beyond any real scene, and a clear error instead of
// an abort mid-render.
inline constexpr double kMaxCoordinate = 1e15;

bool traceable(Vec3 p);
// ParseError at `loc`: "<what> lies at (x, y, z) in world space, outside the range …".
io::ParseError untraceable(Vec3 p, const io::SourceLocation& loc, const std::string& what);
void check_traceable(Vec3 p, const io::SourceLocation& loc, const std::string& what);

// The affine part of a pbrt matrix; ParseError at `loc` for a projective one.
Transform affine(const io::Matrix4& m, const io::SourceLocation& loc, const char* what);

// "%g" of v.
std::string format_number(double v);

// Runs fn: a std::invalid_argument from a lower layer's own check (a BSDF's roughness, a light's
// triangle, a filter's radius, Embree's buffers) becomes a ParseError at `loc`, prefixed by
// `what`; a ParseError, already located, passes as it is.
template <class Fn>
decltype(auto) located(const io::SourceLocation& loc, const std::string& what, Fn&& fn) {
  try {
    return fn();
  } catch (const io::ParseError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(loc, what + e.what());
  }
}

}  // namespace ruleta::render
