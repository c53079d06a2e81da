// Camera transforms for the camera tests: pbrt-v4's LookAt (docs: PBRT-V4-NOTES), as the
// world-from-camera transform the parser builds for a Camera directive after it.
#pragma once

#include "render/geometry.h"
#include "render/transform.h"

namespace ruleta::test {

// Columns (right, up', dir, eye) with dir = normalize(look − eye),
// right = normalize(cross(normalize(up), dir)), up' = cross(dir, right).
inline render::Transform look_at(render::Vec3 eye, render::Vec3 look, render::Vec3 up) {
  const render::Vec3 dir = render::normalize(look - eye);
  const render::Vec3 right = render::normalize(render::cross(render::normalize(up), dir));
  const render::Vec3 new_up = render::cross(dir, right);
  render::Transform t;
  t.m = {{{right.x, new_up.x, dir.x, eye.x},
          {right.y, new_up.y, dir.y, eye.y},
          {right.z, new_up.z, dir.z, eye.z}}};
  return t;
}

}  // namespace ruleta::test
