// A renderer ray as an Embree 3 single ray (float origin and direction, [0, tmax]), for the
// benchmarks that time raw rtcIntersect1/rtcOccluded1 on the rays Ruleta issues.
#pragma once

#include <embree3/rtcore.h>

#include <cmath>

#include "render/geometry.h"

namespace ruleta::bench {

inline RTCRay to_rtc(const render::Ray& r) {
  RTCRay e;
  e.org_x = float(r.o.x), e.org_y = float(r.o.y), e.org_z = float(r.o.z);
  e.dir_x = float(r.d.x), e.dir_y = float(r.d.y), e.dir_z = float(r.d.z);
  e.tnear = 0.0f;
  e.tfar = std::isinf(r.tmax) ? INFINITY : float(r.tmax);
  e.time = 0.0f;
  e.mask = ~0u;
  e.id = 0;
  e.flags = 0;
  return e;
}

}  // namespace ruleta::bench
