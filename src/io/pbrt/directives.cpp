#include "io/pbrt/directives.h"

#include <algorithm>

namespace ruleta::io {

const std::vector<std::string>& directive_names() {
  static const std::vector<std::string> names = {"Accelerator",
                                                 "ActiveTransform",
                                                 "AreaLightSource",
                                                 "Attribute",
                                                 "AttributeBegin",
                                                 "AttributeEnd",
                                                 "Camera",
                                                 "ColorSpace",
                                                 "ConcatTransform",
                                                 "CoordSysTransform",
                                                 "CoordinateSystem",
                                                 "Film",
                                                 "Identity",
                                                 "Import",
                                                 "Include",
                                                 "Integrator",
                                                 "LightSource",
                                                 "LookAt",
                                                 "MakeNamedMaterial",
                                                 "MakeNamedMedium",
                                                 "Material",
                                                 "MediumInterface",
                                                 "NamedMaterial",
                                                 "ObjectBegin",
                                                 "ObjectEnd",
                                                 "ObjectInstance",
                                                 "Option",
                                                 "PixelFilter",
                                                 "ReverseOrientation",
                                                 "Rotate",
                                                 "Sampler",
                                                 "Scale",
                                                 "Shape",
                                                 "Texture",
                                                 "Transform",
                                                 "TransformBegin",
                                                 "TransformEnd",
                                                 "TransformTimes",
                                                 "Translate",
                                                 "WorldBegin",
                                                 "WorldEnd"};
  return names;
}

bool is_directive(std::string_view word) {
  const auto& names = directive_names();
  return std::binary_search(names.begin(), names.end(), word);
}

}  // namespace ruleta::io
