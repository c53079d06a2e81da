// Small Cornell-like scenes for the light-tracing and BDPT tests: a box open toward the camera
// (diffuse walls, red left and green right), a floor with tilted shading normals (so the
// adjoint shading-normal correction matters), one light and one sphere.
#pragma once

#include <string>

namespace ruleta::test {

enum class BidirLight { area, point, sphere, area_and_infinite, distant, spot };
enum class BidirObject { diffuse, glossy, glass, mirror };

inline std::string bidir_scene(BidirLight light, BidirObject object, int w, int h,
                               const std::string& filter = "\"gaussian\"") {
  std::string s =
      "LookAt 0 1 -3.4  0 1 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 40 ]\n"
      "Film \"rgb\" \"integer xresolution\" [ " +
      std::to_string(w) + " ] \"integer yresolution\" [ " + std::to_string(h) + " ]\nPixelFilter " +
      filter +
      "\nWorldBegin\n"
      "Material \"diffuse\" \"rgb reflectance\" [ 0.7 0.7 0.7 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 0 -1  1 0 -1  1 0 1  -1 0 1 ] \"integer indices\" "
      "[ 0 1 2 0 2 3 ]"
      " \"normal N\" [ 0.3 1 0  0 1 0.3  -0.2 1 0  0 1 -0.1 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 2 -1  1 2 -1  1 2 1  -1 2 1 ] \"integer indices\" "
      "[ 0 1 2 0 2 3 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 0 1  1 0 1  1 2 1  -1 2 1 ] \"integer indices\" [ "
      "0 1 2 0 2 3 ]\n"
      "AttributeBegin\nMaterial \"diffuse\" \"rgb reflectance\" [ 0.7 0.15 0.1 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ -1 0 -1  -1 0 1  -1 2 1  -1 2 -1 ] \"integer "
      "indices\" [ 0 1 2 0 2 3 ]\n"
      "AttributeEnd\nAttributeBegin\nMaterial \"diffuse\" \"rgb reflectance\" [ 0.1 0.6 0.15 ]\n"
      "Shape \"trianglemesh\" \"point3 P\" [ 1 0 -1  1 0 1  1 2 1  1 2 -1 ] \"integer indices\" [ "
      "0 1 2 0 2 3 ]\n"
      "AttributeEnd\n";
  switch (light) {
    case BidirLight::area_and_infinite:
      s += "LightSource \"infinite\" \"rgb L\" [ 0.5 0.6 0.8 ]\n";
      [[fallthrough]];
    case BidirLight::area:
      s += "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [ 8 8 8 ]\n"
           "Shape \"trianglemesh\" \"point3 P\" [ -0.3 1.98 -0.3  0.3 1.98 -0.3  0.3 1.98 0.3  "
           "-0.3 1.98 0.3 ]"
           " \"integer indices\" [ 0 1 2 0 2 3 ] \"normal N\" [ 0 -1 0  0 -1 0  0 -1 0  0 -1 0 "
           "]\nAttributeEnd\n";
      break;
    case BidirLight::distant:
      s += "LightSource \"distant\" \"point3 from\" [ 0.3 1 -1 ] \"point3 to\" [ 0 0 0 ] \"rgb L\" "
           "[ 2 2 2 ]\n";
      break;
    case BidirLight::point:
      s += "LightSource \"point\" \"point3 from\" [ 0.2 1.7 -0.1 ] \"rgb I\" [ 2 2 2 ]\n";
      break;
    case BidirLight::spot:  // at the point light's place, aimed at the floor left of centre
      s += "LightSource \"spot\" \"point3 from\" [ 0.2 1.7 -0.1 ] \"point3 to\" [ -0.3 0 0.2 ] "
           "\"float coneangle\" [ 40 ] \"float conedeltaangle\" [ 15 ] \"rgb I\" [ 4 4 4 ]\n";
      break;
    case BidirLight::sphere:
      s += "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [ 10 10 10 ]\nTranslate 0.3 1.6 "
           "0.2\n"
           "Shape \"sphere\" \"float radius\" [ 0.15 ]\nAttributeEnd\n";
      break;
  }
  s += "AttributeBegin\n";
  switch (object) {
    case BidirObject::diffuse:
      s += "Material \"diffuse\" \"rgb reflectance\" [ 0.5 0.5 0.6 ]\n";
      break;
    case BidirObject::glossy:
      s += "Material \"conductor\" \"float roughness\" [ 0.3 ]\n";
      break;
    case BidirObject::glass:
      s += "Material \"dielectric\" \"float eta\" [ 1.5 ]\n";
      break;
    case BidirObject::mirror:
      s += "Material \"conductor\" \"float roughness\" [ 0 ]\n";
      break;
  }
  s += "Translate -0.35 0.4 0.1\nShape \"sphere\" \"float radius\" [ 0.38 ]\nAttributeEnd\n";
  return s;
}

}  // namespace ruleta::test
