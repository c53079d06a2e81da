#include "io/pbrt/shape_mesh.h"

#include <cmath>

#include "io/ply.h"

namespace ruleta::io {

namespace {

TriangleMesh inline_mesh(const ShapeDescription& shape, const WarningSink& warn) {
  const ParamSet& ps = shape.params;
  TriangleMesh mesh;
  const Param* p_param = ps.find("P");
  const std::vector<Double3> p = ps.get_point3s("P");
  if (p.empty())
    throw ParseError(p_param ? p_param->loc : shape.loc,
                     "trianglemesh needs a non-empty \"point3 P\"");
  for (const auto& v : p) {
    const std::array<float, 3> f{static_cast<float>(v[0]), static_cast<float>(v[1]),
                                 static_cast<float>(v[2])};
    if (!std::isfinite(f[0]) || !std::isfinite(f[1]) || !std::isfinite(f[2]))
      throw ParseError(p_param->loc, "parameter 'P': a position does not fit in a float");
    mesh.positions.push_back(f);
  }
  const Param* i_param = ps.find("indices");
  const std::vector<int> idx = ps.get_ints("indices");
  if (!i_param) {
    if (p.size() != 3)
      throw ParseError(shape.loc,
                       "trianglemesh without \"integer indices\" needs exactly 3 "
                       "vertices, found " +
                           std::to_string(p.size()));
    mesh.indices = {0, 1, 2};
  } else {
    if (idx.empty() || idx.size() % 3)
      throw ParseError(i_param->loc, "parameter 'indices' needs a multiple of 3 values, found " +
                                         std::to_string(idx.size()));
    for (int i : idx) {
      if (i < 0 || static_cast<std::size_t>(i) >= p.size())
        throw ParseError(i_param->loc, "parameter 'indices': index " + std::to_string(i) +
                                           " out of range (" + std::to_string(p.size()) +
                                           " vertices)");
      mesh.indices.push_back(static_cast<std::uint32_t>(i));
    }
  }
  if (const Param* n_param = ps.find("N")) {
    const std::vector<Double3> n = ps.get_normals("N");
    if (n.size() == p.size()) {
      for (const auto& v : n)
        mesh.normals.push_back(
            {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
    } else if (warn) {
      warn(n_param->loc, "parameter 'N' has " + std::to_string(n.size()) + " normals for " +
                             std::to_string(p.size()) + " vertices (ignored)");
    }
  }
  if (const Param* uv_param = ps.find("uv")) {
    // pbrt-v3 spelled it "float uv"; accept pairs of floats too.
    std::vector<Double2> uv;
    if (uv_param->type == ParamType::Float) {
      const auto f = ps.get_floats("uv");
      for (std::size_t i = 0; i + 1 < f.size(); i += 2) uv.push_back({f[i], f[i + 1]});
    } else {
      uv = ps.get_point2s("uv");
    }
    if (uv.size() == p.size()) {
      for (const auto& v : uv)
        mesh.uvs.push_back({static_cast<float>(v[0]), static_cast<float>(v[1])});
    } else if (warn) {
      warn(uv_param->loc, "parameter 'uv' has " + std::to_string(uv.size()) + " entries for " +
                              std::to_string(p.size()) + " vertices (ignored)");
    }
  }
  return mesh;
}

}  // namespace

bool is_mesh_shape(const std::string& t) { return t == "trianglemesh" || t == "plymesh"; }

TriangleMesh shape_triangle_mesh(const ShapeDescription& shape, const WarningSink& warn) {
  if (shape.type == "trianglemesh") return inline_mesh(shape, warn);
  if (shape.type != "plymesh")
    throw std::invalid_argument("shape_triangle_mesh: '" + shape.type + "' is not a mesh shape");
  const Param* f = shape.params.find("filename");
  const std::string path = shape.params.get_filename("filename");
  if (path.empty()) throw ParseError(f ? f->loc : shape.loc, "plymesh needs \"string filename\"");
  try {
    return read_ply(path, [&](const std::string& m) {
      if (warn) warn(shape.loc, m);
    });
  } catch (const PlyError& e) {
    throw ParseError(shape.loc, e.what());
  }
}

}  // namespace ruleta::io
