// PLY polygon files (Turk's format, as written by Blender, pbrt's tools, ...): reads ASCII,
// binary_little_endian and binary_big_endian into a TriangleMesh.
//
// Header: `ply`, `format <ascii|binary_little_endian|binary_big_endian> 1.0`, comments and
// obj_info, `element <name> <count>`, `property <type> <name>` or
// `property list <count type> <item type> <name>`, `end_header`. Types: char uchar short
// ushort int uint float double and int8 uint8 int16 uint16 int32 uint32 float32 float64.
//
// Used: element `vertex` — x y z, optional nx ny nz, optional u v (also s t, texture_u
// texture_v, texture_s texture_t); element `face` — the list `vertex_indices` (or
// `vertex_index`). Triangles are kept, quads split into (0,1,2) and (0,2,3) (listed in
// TriangleMesh::quads), larger polygons fan-triangulated (with a warning); faces with fewer than 3
// vertices are dropped (warning). Everything else — other elements, other properties, lists
// anywhere — is read past correctly and ignored.
//
// Validation: every integer-typed value (list lengths and indices among them) is an integer
// within its declared type, every index addresses a vertex, positions are finite, and a list
// length or element count that the rest of the file cannot hold is truncation, found before
// anything is allocated. Errors name where they happen: "file:line:column: message" in the
// header and in ASCII data, "file: byte N: message" in binary data.
//
// read_ply reads regular files only (io/files.h): a device or FIFO is refused.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/triangle_mesh.h"

namespace ruleta::io {

// what() is one line: "<file>: <message>".
class PlyError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

using PlyWarningSink = std::function<void(const std::string&)>;

TriangleMesh read_ply(const std::string& path, const PlyWarningSink& warn = {});
// The same from bytes in memory; `name` stands for the file in messages.
TriangleMesh parse_ply(std::string_view bytes, const std::string& name,
                       const PlyWarningSink& warn = {});

}  // namespace ruleta::io
