#include "render/shapes/loop_subdivision.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "render/factory_support.h"
#include "render/shapes/shape_factory.h"
#include "render/shapes/triangle_mesh.h"

namespace ruleta::render {

namespace {

constexpr int kNone = -1;
int next(int i) { return (i + 1) % 3; }
int prev(int i) { return (i + 2) % 3; }

// A triangle: its vertices and, across its edge (v[i], v[next(i)]), the neighbouring face.
struct Face {
  int v[3];
  int f[3] = {kNone, kNone, kNone};
  int children[4] = {kNone, kNone, kNone, kNone};
};

struct Vertex {
  Vec3 p;
  int start_face = kNone;  // any face that uses it (the last one, as pbrt-v4 keeps)
  int child = kNone;
  bool boundary = false;
};

// A subdivision mesh with pbrt-v4's traversal of the faces around a vertex.
struct SubdivisionMesh {
  std::vector<Vertex> vertices;
  std::vector<Face> faces;

  int vnum(int face, int vert) const {
    const Face& f = faces[face];
    for (int i = 0; i < 3; ++i)
      if (f.v[i] == vert) return i;
    throw std::logic_error("loop subdivision: vertex not in face");
  }
  int next_face(int face, int vert) const { return faces[face].f[vnum(face, vert)]; }
  int prev_face(int face, int vert) const { return faces[face].f[prev(vnum(face, vert))]; }
  int next_vert(int face, int vert) const { return faces[face].v[next(vnum(face, vert))]; }
  int prev_vert(int face, int vert) const { return faces[face].v[prev(vnum(face, vert))]; }
  int other_vert(int face, int a, int b) const {
    for (int v : faces[face].v)
      if (v != a && v != b) return v;
    throw std::logic_error("loop subdivision: degenerate face");
  }

  // Faces around an interior vertex; faces + 1 around a boundary vertex.
  int valence(int vert) const {
    const Vertex& v = vertices[vert];
    int n = 1;
    int f = v.start_face;
    if (!v.boundary) {
      while ((f = next_face(f, vert)) != v.start_face) ++n;
      return n;
    }
    while ((f = next_face(f, vert)) != kNone) ++n;
    f = v.start_face;
    while ((f = prev_face(f, vert)) != kNone) ++n;
    return n + 1;
  }

  // The neighbours of vert in pbrt-v4's order: around an interior vertex from its start face
  // on; around a boundary vertex from one boundary neighbour to the other.
  void one_ring(int vert, std::vector<int>& ring) const {
    ring.clear();
    const Vertex& v = vertices[vert];
    int face = v.start_face;
    if (!v.boundary) {
      do {
        ring.push_back(next_vert(face, vert));
        face = next_face(face, vert);
      } while (face != v.start_face);
      return;
    }
    for (int f2; (f2 = next_face(face, vert)) != kNone;) face = f2;
    ring.push_back(next_vert(face, vert));
    do {
      ring.push_back(prev_vert(face, vert));
      face = prev_face(face, vert);
    } while (face != kNone);
  }

  // (1 − n β) v + β Σ v_i over the one-ring.
  Vec3 weight_one_ring(int vert, double beta, std::vector<int>& ring) const {
    one_ring(vert, ring);
    const double n = static_cast<double>(ring.size());
    Vec3 p = vertices[vert].p * (1.0 - n * beta);
    for (int r : ring) p = p + vertices[r].p * beta;
    return p;
  }
  // (1 − 2β) v + β (v_1 + v_n): the two boundary neighbours.
  Vec3 weight_boundary(int vert, double beta, std::vector<int>& ring) const {
    one_ring(vert, ring);
    return vertices[vert].p * (1.0 - 2.0 * beta) +
           (vertices[ring.front()].p + vertices[ring.back()].p) * beta;
  }
};

double loop_beta(int valence) { return valence == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * valence); }
double loop_gamma(int valence) { return 1.0 / (valence + 3.0 / (8.0 * loop_beta(valence))); }

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)),
             hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// The mesh of the input triangles, with neighbours and boundary flags (unused vertices
// dropped, topology checked).
SubdivisionMesh build_mesh(const std::vector<Vec3>& positions,
                           const std::vector<std::uint32_t>& indices) {
  if (indices.size() % 3 != 0)
    throw std::invalid_argument("loopsubdiv: the index count " + std::to_string(indices.size()) +
                                " is not a multiple of 3");
  // The used vertices, in their input order.
  std::vector<int> remap(positions.size(), kNone);
  for (std::uint32_t i : indices) {
    if (i >= positions.size())
      throw std::invalid_argument("loopsubdiv: index " + std::to_string(i) + " out of range (" +
                                  std::to_string(positions.size()) + " vertices)");
    remap[i] = 0;
  }
  SubdivisionMesh m;
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = static_cast<int>(m.vertices.size());
      m.vertices.push_back({positions[i]});
    }
  const std::size_t nf = indices.size() / 3;
  m.faces.resize(nf);
  for (std::size_t i = 0; i < nf; ++i) {
    Face& f = m.faces[i];
    for (int j = 0; j < 3; ++j) {
      f.v[j] = remap[indices[3 * i + j]];
      m.vertices[f.v[j]].start_face = static_cast<int>(i);
    }
    if (f.v[0] == f.v[1] || f.v[1] == f.v[2] || f.v[2] == f.v[0])
      throw std::invalid_argument("loopsubdiv: triangle " + std::to_string(i) +
                                  " repeats a vertex");
  }
  // Pair the faces along each edge: (face, edge number) of its first face, and how many.
  struct EdgeUse {
    int face, edge, count;
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(indices.size());
  for (std::size_t i = 0; i < nf; ++i)
    for (int e = 0; e < 3; ++e) {
      Face& f = m.faces[i];
      const int a = f.v[e], b = f.v[next(e)];
      auto [it, inserted] = edges.try_emplace(edge_key(a, b), EdgeUse{int(i), e, 1});
      if (inserted) continue;
      EdgeUse& use = it->second;
      if (++use.count > 2)
        throw std::invalid_argument(
            "loopsubdiv: an edge is shared by more than two triangles "
            "(triangle " +
            std::to_string(i) + ")");
      Face& g = m.faces[use.face];
      if (g.v[use.edge] == a)
        throw std::invalid_argument("loopsubdiv: triangles " + std::to_string(use.face) + " and " +
                                    std::to_string(i) +
                                    " share an edge in the same direction (inconsistent "
                                    "orientation)");
      g.f[use.edge] = static_cast<int>(i);
      f.f[e] = use.face;
    }
  for (int v = 0; v < int(m.vertices.size()); ++v) {
    int f = m.vertices[v].start_face;
    do f = m.next_face(f, v);
    while (f != kNone && f != m.vertices[v].start_face);
    m.vertices[v].boundary = f == kNone;
  }
  return m;
}

// One step of 1-to-4 refinement: even vertices first (in order), then one odd vertex per edge
// (in the order of their first face and edge), four children per face.
SubdivisionMesh refine(const SubdivisionMesh& m) {
  SubdivisionMesh out;
  out.vertices.reserve(m.vertices.size() * 4);
  out.faces.resize(4 * m.faces.size());
  std::vector<Vertex> even(m.vertices.size());
  std::vector<int> ring;
  for (int v = 0; v < int(m.vertices.size()); ++v) {
    const Vertex& old = m.vertices[v];
    Vertex& c = even[v];
    c.boundary = old.boundary;
    c.p = old.boundary ? m.weight_boundary(v, 1.0 / 8.0, ring)
                       : m.weight_one_ring(v, loop_beta(m.valence(v)), ring);
    // The child of the face's corner at v.
    c.start_face = 4 * old.start_face + m.vnum(old.start_face, v);
  }
  out.vertices = std::move(even);
  std::unordered_map<std::uint64_t, int> edge_vertex;
  edge_vertex.reserve(m.faces.size() * 2);
  for (int fi = 0; fi < int(m.faces.size()); ++fi) {
    const Face& f = m.faces[fi];
    for (int k = 0; k < 3; ++k) {
      const int a = f.v[k], b = f.v[next(k)];
      auto [it, inserted] =
          edge_vertex.try_emplace(edge_key(a, b), static_cast<int>(out.vertices.size()));
      if (!inserted) continue;
      Vertex odd;
      odd.boundary = f.f[k] == kNone;
      odd.start_face = 4 * fi + 3;
      const Vec3 pa = m.vertices[a].p, pb = m.vertices[b].p;
      if (odd.boundary) {
        odd.p = (pa + pb) * 0.5;
      } else {
        odd.p = (pa + pb) * (3.0 / 8.0) +
                (m.vertices[m.other_vert(fi, a, b)].p + m.vertices[m.other_vert(f.f[k], a, b)].p) *
                    (1.0 / 8.0);
      }
      out.vertices.push_back(odd);
    }
  }
  // Children: child j keeps corner j, child 3 is the middle triangle of the edge vertices.
  for (int fi = 0; fi < int(m.faces.size()); ++fi) {
    const Face& f = m.faces[fi];
    Face* ch = &out.faces[4 * fi];
    for (int j = 0; j < 3; ++j) {
      ch[3].f[j] = 4 * fi + next(j);
      ch[j].f[next(j)] = 4 * fi + 3;
      const int f2 = f.f[j];
      ch[j].f[j] = f2 != kNone ? 4 * f2 + m.vnum(f2, f.v[j]) : kNone;
      const int f3 = f.f[prev(j)];
      ch[j].f[prev(j)] = f3 != kNone ? 4 * f3 + m.vnum(f3, f.v[j]) : kNone;
    }
    for (int j = 0; j < 3; ++j) {
      ch[j].v[j] = f.v[j];  // even vertices keep their index
      const int odd = edge_vertex.at(edge_key(f.v[j], f.v[next(j)]));
      ch[j].v[next(j)] = odd;
      ch[next(j)].v[j] = odd;
      ch[3].v[j] = odd;
    }
  }
  return out;
}

// pbrt-v4's tangent T of a boundary vertex at p with ring v_1 … v_n (S = v_n − v_1).
Vec3 boundary_tangent(Vec3 p, const std::vector<Vec3>& r) {
  const int n = static_cast<int>(r.size());
  if (n == 2) return r[0] + r[1] - p * 2.0;
  if (n == 3) return r[1] - p;
  if (n == 4) return r[0] * -1.0 + r[1] * 2.0 + r[2] * 2.0 - r[3] - p * 2.0;
  const double theta = kPi / (n - 1);
  Vec3 t = (r[0] + r[n - 1]) * std::sin(theta);
  for (int k = 1; k < n - 1; ++k)
    t = t + r[k] * ((2.0 * std::cos(theta) - 2.0) * std::sin(k * theta));
  return -t;
}

}  // namespace

LoopSurface loop_subdivide(const std::vector<Vec3>& positions,
                           const std::vector<std::uint32_t>& indices, int levels) {
  if (levels < 0) throw std::invalid_argument("loopsubdiv: levels must not be negative");
  SubdivisionMesh m = build_mesh(positions, indices);
  for (int i = 0; i < levels; ++i) m = refine(m);

  const std::size_t nv = m.vertices.size();
  LoopSurface s;
  s.positions.resize(nv);
  std::vector<int> ring;
  for (int v = 0; v < int(nv); ++v)
    s.positions[v] = m.vertices[v].boundary ? m.weight_boundary(v, 1.0 / 5.0, ring)
                                            : m.weight_one_ring(v, loop_gamma(m.valence(v)), ring);
  for (int v = 0; v < int(nv); ++v) m.vertices[v].p = s.positions[v];

  s.normals.resize(nv);
  std::vector<Vec3> rp;
  for (int v = 0; v < int(nv); ++v) {
    m.one_ring(v, ring);
    rp.clear();
    for (int r : ring) rp.push_back(m.vertices[r].p);
    const int n = static_cast<int>(rp.size());
    Vec3 S, T;
    if (!m.vertices[v].boundary) {
      for (int j = 0; j < n; ++j) {
        S = S + rp[j] * std::cos(2.0 * kPi * j / n);
        T = T + rp[j] * std::sin(2.0 * kPi * j / n);
      }
    } else {
      S = rp[n - 1] - rp[0];
      T = boundary_tangent(m.vertices[v].p, rp);
    }
    s.normals[v] = cross(S, T);
  }
  s.indices.reserve(3 * m.faces.size());
  for (const Face& f : m.faces)
    for (int v : f.v) s.indices.push_back(static_cast<std::uint32_t>(v));
  return s;
}

void create_loop_subdivision(const ShapeContext& ctx) {
  const io::ShapeDescription& s = ctx.shape;
  const io::Param* levels_param = s.params.find("levels");
  const int levels = s.params.get_int("levels", 3);
  if (levels < 0 || levels > 10)
    throw io::ParseError(levels_param ? levels_param->loc : s.loc,
                         "loopsubdiv: 'levels' must lie in [0, 10], got " + std::to_string(levels));
  (void)s.params.get_string("scheme", "loop");  // pbrt-v4 reads it and ignores it
  const io::Param* p_param = s.params.find("P");
  const io::Param* i_param = s.params.find("indices");
  if (!p_param) throw io::ParseError(s.loc, "loopsubdiv: vertex positions \"P\" are missing");
  if (!i_param) throw io::ParseError(s.loc, "loopsubdiv: vertex indices \"indices\" are missing");
  std::vector<Vec3> positions;
  for (const auto& p : s.params.get_point3s("P")) positions.push_back({p[0], p[1], p[2]});
  std::vector<std::uint32_t> indices;
  for (int i : s.params.get_ints("indices")) {
    if (i < 0)
      throw io::ParseError(i_param->loc, "loopsubdiv: negative index " + std::to_string(i));
    indices.push_back(static_cast<std::uint32_t>(i));
  }
  if (indices.empty()) throw io::ParseError(i_param->loc, "loopsubdiv: no indices");
  const LoopSurface surface =
      located(i_param->loc, "", [&] { return loop_subdivide(positions, indices, levels); });

  io::TriangleMesh mesh;
  mesh.indices = surface.indices;
  // A degenerate limit normal: the sum of its triangles' normals instead (pbrt-v4 keeps 0).
  std::vector<Vec3> normals = surface.normals;
  std::vector<Vec3> face_sum(normals.size());
  for (std::size_t t = 0; t < surface.indices.size(); t += 3) {
    const Vec3 a = surface.positions[surface.indices[t]],
               b = surface.positions[surface.indices[t + 1]],
               c = surface.positions[surface.indices[t + 2]];
    const Vec3 n = cross(a - c, b - c);
    for (int k = 0; k < 3; ++k)
      face_sum[surface.indices[t + k]] = face_sum[surface.indices[t + k]] + n;
  }
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const double l2 = length_squared(normals[v]);
    // The rings' normals point against the counter-clockwise winding (see the header).
    if (!(l2 > 0.0) || !std::isfinite(l2)) normals[v] = -face_sum[v];
  }
  for (std::size_t v = 0; v < surface.positions.size(); ++v) {
    const Vec3 p = surface.positions[v], n = normalize(normals[v]);
    mesh.positions.push_back({float(p.x), float(p.y), float(p.z)});
    mesh.normals.push_back({float(n.x), float(n.y), float(n.z)});
  }
  add_triangle_mesh(ctx, std::move(mesh));
}

}  // namespace ruleta::render
