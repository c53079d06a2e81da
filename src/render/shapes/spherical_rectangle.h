// Sampling a rectangle uniformly in the solid angle it subtends at a point o: Ureña, Fajardo &
// King 2013, "An Area-Preserving Parametrization for Spherical Rectangles".
//
// In the local frame (x, y, z) of the rectangle (x, y along its edges, z toward o's side turned
// so the rectangle lies at z = z0 < 0) it spans [x0, x1] × [y0, y1]. The planes through o and
// consecutive edges have inner normals n_i and interior angles γ_i = acos(−n_i·n_{i+1}); the
// solid angle is the spherical excess S = Σ γ_i − 2π. A sample (u1, u2) picks x_u so that the
// sub-rectangle [x0, x_u] × [y0, y1] subtends u1 S (the closed form of section 3, with
// b0 = n0·z, b1 = n2·z, k = 2π − γ2 − γ3), then y with h = y/√(x_u² + z0² + y²) uniform between
// its values at y0 and y1; the density is 1/S per unit solid angle.
#pragma once

#include <optional>

#include "render/geometry.h"

namespace ruleta::render {

struct SphericalRectangle {
  Vec3 o, x, y, z;
  double x0, y0, x1, y1, z0;
  double b0, b1, k, S;
};

// The rectangle with a corner and its two orthogonal edges seen from o; nullopt when o lies in
// its plane (S = 0) or S is not finite.
std::optional<SphericalRectangle> spherical_rectangle(Vec3 corner, Vec3 ex, Vec3 ey, Vec3 o);
// The point of the rectangle for u ∈ [0, 1)²; (0, 0) maps to `corner`, (1, 0) to corner + ex,
// (0, 1) to corner + ey.
Vec3 sample_spherical_rectangle(const SphericalRectangle& q, Vec2 u);
// The u that sample_spherical_rectangle maps to the point x of the rectangle: u1 the solid
// angle of [x0, x_u] × [y0, y1] over S, u2 where h lies between its values at y0 and y1.
Vec2 invert_spherical_rectangle(const SphericalRectangle& q, Vec3 x);

}  // namespace ruleta::render
