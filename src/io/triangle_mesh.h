// TriangleMesh: what a mesh shape (pbrt `trianglemesh`, `plymesh`) becomes after reading, in
// object space. Single precision, because that is what Embree consumes; validated on the way
// in: every index addresses a vertex, normals and uvs are either absent or one per vertex,
// every position is finite.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace ruleta::io {

struct TriangleMesh {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<float, 3>> normals;  // empty, or positions.size() shading normals
  std::vector<std::array<float, 2>> uvs;      // empty, or positions.size() texture coordinates
  std::vector<std::uint32_t> indices;         // 3 per triangle, each < positions.size()
  // Triangles t (increasing) that are, with t + 1, the two halves of one quad face of a PLY
  // file: pbrt-v4 makes such a quad one bilinear patch, one area light, and normalises an area
  // light's `power` over that face, not over each half.
  std::vector<std::uint32_t> quads;

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace ruleta::io
