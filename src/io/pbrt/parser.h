// Parser for pbrt-v4 scene files (pbrt.org/fileformat-v4): reads the text and applies
// pbrt-v4's graphics-state semantics, producing a SceneDescription (see scene_description.h
// for what it holds and what is left to the scene builder).
//
// Directives: LookAt Transform ConcatTransform Translate Scale Rotate Identity
// CoordinateSystem CoordSysTransform TransformTimes ActiveTransform ReverseOrientation
// Camera Film Sampler PixelFilter Integrator Accelerator ColorSpace Option WorldBegin
// AttributeBegin AttributeEnd TransformBegin TransformEnd (deprecated) Attribute
// MakeNamedMaterial NamedMaterial Material Texture Shape AreaLightSource LightSource
// MakeNamedMedium MediumInterface Include Import ObjectBegin ObjectEnd ObjectInstance.
//
// Blocks as in pbrt-v4: Camera, Film, Sampler, PixelFilter, Integrator, Accelerator,
// TransformTimes and WorldBegin only before WorldBegin; ReverseOrientation, attribute blocks,
// materials, textures, shapes, lights and instancing only after it; the rest anywhere.
//
// Errors throw ParseError ("file:line:column: message"): a syntax error, an unknown directive
// (with the closest directive name, "did you mean …"), a bad number, a missing ']', a
// directive in the wrong block, AttributeEnd without AttributeBegin, an unreadable file (also
// an Include'd one), an include cycle, a parameter type mismatch, an undefined named material
// or object, an unknown colour space. Diagnostics (an empty sink drops them): notes for
// pbrt-v3 spellings and deprecated directives; unsupported for media, animated transforms
// (the start transform is used), motion blur, colour spaces other than srgb, area lights in
// object prototypes.
//
// File names: relative names (Include, Import, ParamSet::get_filename) resolve as in
// pbrt-v4 against the search directory — the folder of the top-level file — and, when the
// file is not there, against the folder of the file that names it.
//
// Limits that keep hostile input finite: Include depth 64, attribute nesting 10000,
// 2'000'000 shapes made by ObjectInstance.
#pragma once

#include <string>

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/scene_description.h"

namespace ruleta::io {

SceneDescription parse_pbrt_file(const std::string& path, const Diagnostics& diag = {});

// `virtual_name` names the text in locations; `base_dir` is the search directory for
// relative file names ("" = the current directory).
SceneDescription parse_pbrt_string(const std::string& text, const std::string& virtual_name,
                                   const std::string& base_dir, const Diagnostics& diag = {});

}  // namespace ruleta::io
