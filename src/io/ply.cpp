#include "io/ply.h"

#include "io/files.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace ruleta::io {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalar_from_name(const std::string& s) {
  if (s == "char" || s == "int8") return Scalar::Int8;
  if (s == "uchar" || s == "uint8") return Scalar::UInt8;
  if (s == "short" || s == "int16") return Scalar::Int16;
  if (s == "ushort" || s == "uint16") return Scalar::UInt16;
  if (s == "int" || s == "int32") return Scalar::Int32;
  if (s == "uint" || s == "uint32") return Scalar::UInt32;
  if (s == "float" || s == "float32") return Scalar::Float32;
  if (s == "double" || s == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 1;
}

bool is_integer(Scalar s) { return s != Scalar::Float32 && s != Scalar::Float64; }

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool is_list = false;
  Scalar count_type = Scalar::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

const char* scalar_name(Scalar s) {
  switch (s) {
    case Scalar::Int8:
      return "int8";
    case Scalar::UInt8:
      return "uchar";
    case Scalar::Int16:
      return "int16";
    case Scalar::UInt16:
      return "uint16";
    case Scalar::Int32:
      return "int32";
    case Scalar::UInt32:
      return "uint32";
    case Scalar::Float32:
      return "float32";
    case Scalar::Float64:
      return "float64";
  }
  return "?";
}

// The range of an integer type: every value of it is exact in a double.
std::pair<double, double> integer_range(Scalar s) {
  switch (s) {
    case Scalar::Int8:
      return {-128.0, 127.0};
    case Scalar::UInt8:
      return {0.0, 255.0};
    case Scalar::Int16:
      return {-32768.0, 32767.0};
    case Scalar::UInt16:
      return {0.0, 65535.0};
    case Scalar::Int32:
      return {-2147483648.0, 2147483647.0};
    default:
      return {0.0, 4294967295.0};
  }
}

std::string format_integer(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

// Reads the values after the header, one scalar at a time, with bounds checks. Every error names
// where it happened: "file:line:column:" in ASCII data, "file: byte N:" in binary data.
class DataReader {
 public:
  DataReader(std::string_view data, std::size_t offset, Format format, const std::string& name)
      : data_(data), pos_(offset), format_(format), name_(name) {}

  // What is being read, for messages; the text is only built when something fails.
  struct Context {
    const Element* element = nullptr;
    std::uint64_t index = 0;
    const Property* prop = nullptr;
    bool list_length = false;
    std::string str() const {
      return std::string(list_length ? "the list length of " : "") + "property '" + prop->name +
             "' of " + element->name + " " + std::to_string(index) + " (of " +
             std::to_string(element->count) + ")";
    }
  };

  // A value of `type`; an integer type's value is an integer within the type's range.
  double read(Scalar type, const Context& what) {
    start_ = pos_;
    if (format_ != Format::Ascii) return read_binary(type, what);
    const std::string_view tok = token(what);
    double v = 0.0;
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (*b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e)
      fail_here("expected a number for " + what.str() + ", found '" +
                std::string(tok.substr(0, 40)) + "'");
    if (is_integer(type)) {
      const auto [lo, hi] = integer_range(type);
      if (!(v >= lo && v <= hi && v == std::floor(v)))
        fail_here(what.str() + " must be an integer in [" + format_integer(lo) + ", " +
                  format_integer(hi) + "] (" + scalar_name(type) + "), found '" +
                  std::string(tok.substr(0, 40)) + "'");
    }
    return v;
  }

  // A list length: an integer of its type, at least 0, whose `n` entries of `item` can still
  // be in the file (binary: n·size bytes; ASCII: n numbers and the blanks between them).
  std::uint64_t read_count(Scalar type, Scalar item, const Context& what) {
    const double c = read(type, what);
    const auto [lo, hi] = integer_range(type);
    if (c < 0.0)  // binary signed types (ASCII values were checked against [lo, hi] by read)
      fail_here(what.str() + " must be an integer in [0, " + format_integer(hi) + "] (" +
                scalar_name(type) + "), found " + format_integer(c));
    const auto n = static_cast<std::uint64_t>(c);
    const std::uint64_t need =
        format_ == Format::Ascii ? (n == 0 ? 0 : 2 * n - 1) : n * scalar_size(item);
    if (need > remaining())
      fail_here("file is truncated: " + what.str() + " declares " + std::to_string(n) +
                " entries, but only " + std::to_string(remaining()) + " bytes remain");
    (void)lo;
    return n;
  }

  std::size_t remaining() const { return data_.size() - pos_; }

  // An error at the start of the value just read.
  [[noreturn]] void fail_here(const std::string& message) const { fail_at(start_, message); }

 private:
  [[noreturn]] void fail_at(std::size_t at, const std::string& message) const {
    if (format_ != Format::Ascii)
      throw PlyError(name_ + ": byte " + std::to_string(at) + ": " + message);
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < at && i < data_.size(); ++i) {
      if (data_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw PlyError(name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                   message);
  }

  std::string_view token(const Context& what) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    start_ = pos_;
    if (pos_ >= data_.size())
      fail_here("file is truncated: unexpected end of data while reading " + what.str());
    std::size_t end = pos_;
    while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
    const std::string_view tok = data_.substr(pos_, end - pos_);
    pos_ = end;
    return tok;
  }

  double read_binary(Scalar type, const Context& what) {
    const std::size_t n = scalar_size(type);
    if (data_.size() - pos_ < n)
      fail_here("file is truncated: unexpected end of data while reading " + what.str());
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    const bool file_little = format_ == Format::BinaryLittle;
    if (file_little != (std::endian::native == std::endian::little))
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (type) {
      case Scalar::Int8: {
        std::int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case Scalar::UInt8:
        return b[0];
      case Scalar::Int16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::UInt16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::Int32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::UInt32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0.0;
  }

  std::string_view data_;
  std::size_t pos_;
  std::size_t start_ = 0;  // where the value being read begins
  Format format_;
  const std::string& name_;
};

// The blank-separated words of a header line, and the column (1-based) where each begins.
std::vector<std::string> split_words(const std::string& line, std::vector<std::size_t>& columns) {
  std::vector<std::string> w;
  columns.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) {
      w.push_back(line.substr(start, i - start));
      columns.push_back(start + 1);
    }
  }
  return w;
}

}  // namespace

TriangleMesh parse_ply(std::string_view bytes, const std::string& name,
                       const PlyWarningSink& warn) {
  const auto fail = [&](const std::string& m) -> void { throw PlyError(name + ": " + m); };

  // ---- header ----
  std::size_t pos = 0;
  int line_no = 0;
  auto next_line = [&]() -> std::optional<std::string> {
    if (pos >= bytes.size()) return std::nullopt;
    std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) nl = bytes.size();
    std::string line(bytes.substr(pos, nl - pos));
    pos = std::min(nl + 1, bytes.size());
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  };
  {
    auto first = next_line();
    if (!first || *first != "ply") fail("not a PLY file (the first line must be 'ply')");
  }
  std::optional<Format> format;
  std::vector<Element> elements;
  bool ended = false;
  while (auto line = next_line()) {
    std::vector<std::size_t> columns;
    const auto w = split_words(*line, columns);
    if (w.empty()) continue;
    // "file:line:column" of word k of this line.
    const auto at = [&](std::size_t k) {
      return name + ":" + std::to_string(line_no) + ":" +
             std::to_string(columns[std::min(k, columns.size() - 1)]);
    };
    const auto fail_word = [&](std::size_t k, const std::string& m) {
      throw PlyError(at(k) + ": " + m);
    };
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() < 2) fail_word(0, "'format' needs a format name");
      if (w[1] == "ascii")
        format = Format::Ascii;
      else if (w[1] == "binary_little_endian")
        format = Format::BinaryLittle;
      else if (w[1] == "binary_big_endian")
        format = Format::BinaryBig;
      else
        fail_word(1, "unknown format '" + w[1].substr(0, 40) + "'");
    } else if (w[0] == "element") {
      if (w.size() != 3) fail_word(0, "expected 'element <name> <count>'");
      Element e;
      e.name = w[1];
      auto [p, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      if (ec != std::errc() || p != w[2].data() + w[2].size())
        fail_word(2, "bad element count '" + w[2].substr(0, 40) + "'");
      elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (elements.empty()) fail_word(0, "property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        auto ct = scalar_from_name(w[2]);
        auto it = scalar_from_name(w[3]);
        if (!ct || !it)
          fail_word(!ct ? 2 : 3, "unknown type in list property '" + w[4].substr(0, 40) + "'");
        if (!is_integer(*ct))
          fail_word(2, "list count type of '" + w[4].substr(0, 40) + "' must be an integer type");
        p.is_list = true;
        p.count_type = *ct;
        p.type = *it;
        p.name = w[4];
      } else if (w.size() == 3) {
        auto t = scalar_from_name(w[1]);
        if (!t) fail_word(1, "unknown property type '" + w[1].substr(0, 40) + "'");
        p.type = *t;
        p.name = w[2];
      } else {
        fail_word(
            0, "expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      elements.back().props.push_back(std::move(p));
    } else {
      fail_word(0, "unknown header keyword '" + w[0].substr(0, 40) + "'");
    }
  }
  if (!ended) fail("the header has no 'end_header' line (file truncated?)");
  if (!format) fail("the header has no 'format' line");

  // ---- layout of the elements we use ----
  const Element* vertex_el = nullptr;
  const Element* face_el = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex" && !vertex_el) vertex_el = &e;
    if (e.name == "face" && !face_el) face_el = &e;
  }
  if (!vertex_el) fail("no 'vertex' element");
  if (!face_el) fail("no 'face' element (a point cloud is not a mesh)");
  if (vertex_el->count > std::numeric_limits<std::uint32_t>::max())
    fail("too many vertices (" + std::to_string(vertex_el->count) + ")");

  auto find_prop = [](const Element& e, std::initializer_list<const char*> names) -> int {
    for (const char* n : names)
      for (std::size_t i = 0; i < e.props.size(); ++i)
        if (!e.props[i].is_list && e.props[i].name == n) return static_cast<int>(i);
    return -1;
  };
  const int px = find_prop(*vertex_el, {"x"}), py = find_prop(*vertex_el, {"y"}),
            pz = find_prop(*vertex_el, {"z"});
  if (px < 0 || py < 0 || pz < 0) fail("the vertex element lacks x, y or z");
  int nx = find_prop(*vertex_el, {"nx"}), ny = find_prop(*vertex_el, {"ny"}),
      nz = find_prop(*vertex_el, {"nz"});
  if ((nx >= 0 || ny >= 0 || nz >= 0) && (nx < 0 || ny < 0 || nz < 0)) {
    if (warn) warn(name + ": incomplete vertex normals (need nx, ny and nz); normals ignored");
    nx = ny = nz = -1;
  }
  int pu = find_prop(*vertex_el, {"u", "s", "texture_u", "texture_s"});
  int pv = find_prop(*vertex_el, {"v", "t", "texture_v", "texture_t"});
  if ((pu >= 0) != (pv >= 0)) {
    if (warn) warn(name + ": only one texture coordinate per vertex; uvs ignored");
    pu = pv = -1;
  }
  int face_list = -1;
  for (const char* n : {"vertex_indices", "vertex_index"})
    for (std::size_t i = 0; i < face_el->props.size() && face_list < 0; ++i)
      if (face_el->props[i].is_list && face_el->props[i].name == n) face_list = static_cast<int>(i);
  if (face_list < 0) fail("the face element has no list property 'vertex_indices'");
  if (!is_integer(face_el->props[face_list].type)) fail("face indices must have an integer type");

  // ---- data ----
  DataReader in(bytes, pos, *format, name);
  TriangleMesh mesh;
  const std::uint64_t vertex_count = vertex_el->count;
  bool warned_polygon = false, warned_degenerate = false;
  std::vector<double> row;
  for (const Element& e : elements) {
    // Every element needs at least one byte per property (binary: its size; ASCII: a digit),
    // so a count the file cannot hold is truncation — found before allocating anything.
    std::size_t min_bytes = 0;
    for (const auto& p : e.props)
      min_bytes += p.is_list ? scalar_size(p.count_type) : scalar_size(p.type);
    if (*format == Format::Ascii) min_bytes = e.props.size();
    if (min_bytes > 0 && e.count > in.remaining() / min_bytes)
      fail("file is truncated: element '" + e.name + "' declares " + std::to_string(e.count) +
           " entries but only " + std::to_string(in.remaining()) + " bytes of data remain");
    if (e.props.empty()) continue;  // entries of no bytes: nothing to read, whatever their count
    const bool is_vertex = &e == vertex_el, is_face = &e == face_el;
    if (is_vertex) {
      mesh.positions.reserve(e.count);
      if (nx >= 0) mesh.normals.reserve(e.count);
      if (pu >= 0) mesh.uvs.reserve(e.count);
    }
    row.assign(e.props.size(), 0.0);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        DataReader::Context what{&e, i, &p, false};
        if (!p.is_list) {
          row[k] = in.read(p.type, what);
          continue;
        }
        what.list_length = true;
        const std::uint64_t n = in.read_count(p.count_type, p.type, what);
        what.list_length = false;
        if (!(is_face && static_cast<int>(k) == face_list)) {
          for (std::uint64_t j = 0; j < n; ++j) in.read(p.type, what);
          continue;
        }
        std::uint32_t idx[3] = {0, 0, 0};
        std::uint32_t first = 0, prev = 0;
        if (n == 4) mesh.quads.push_back(static_cast<std::uint32_t>(mesh.indices.size() / 3));
        for (std::uint64_t j = 0; j < n; ++j) {
          const double v = in.read(p.type, what);  // an integer of the index type
          if (v < 0 || v >= static_cast<double>(vertex_count))
            in.fail_here("face " + std::to_string(i) + ": vertex index " + format_integer(v) +
                         " out of range (" + std::to_string(vertex_count) + " vertices)");
          const auto u = static_cast<std::uint32_t>(v);
          if (j == 0) first = u;
          if (j >= 2) {
            idx[0] = first;
            idx[1] = prev;
            idx[2] = u;
            mesh.indices.insert(mesh.indices.end(), idx, idx + 3);
          }
          prev = u;
        }
        if (n > 4 && !warned_polygon) {
          warned_polygon = true;
          if (warn) warn(name + ": faces with more than 4 vertices are fan-triangulated");
        }
        if (n < 3 && !warned_degenerate) {
          warned_degenerate = true;
          if (warn) warn(name + ": faces with fewer than 3 vertices are dropped");
        }
      }
      if (is_vertex) {
        const std::array<float, 3> pos3{static_cast<float>(row[px]), static_cast<float>(row[py]),
                                        static_cast<float>(row[pz])};
        if (!std::isfinite(pos3[0]) || !std::isfinite(pos3[1]) || !std::isfinite(pos3[2]))
          fail("vertex " + std::to_string(i) + " has a non-finite position");
        mesh.positions.push_back(pos3);
        if (nx >= 0)
          mesh.normals.push_back({static_cast<float>(row[nx]), static_cast<float>(row[ny]),
                                  static_cast<float>(row[nz])});
        if (pu >= 0) mesh.uvs.push_back({static_cast<float>(row[pu]), static_cast<float>(row[pv])});
      }
    }
  }
  if (mesh.indices.empty()) fail("the mesh has no triangles");
  return mesh;
}

TriangleMesh read_ply(const std::string& path, const PlyWarningSink& warn) {
  std::string bytes;
  try {
    bytes = read_regular_file(path);
  } catch (const FileError& e) {
    throw PlyError(path + ": " + e.what());
  }
  return parse_ply(bytes, path, warn);
}

}  // namespace ruleta::io
