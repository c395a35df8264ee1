// Single precision that never rounds a bound down. Internal to the library.
#pragma once

#include <cmath>

namespace ccd {

// The least float >= x: stored radii and lengths stay bounds after rounding.
inline float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f : std::nextafter(f, INFINITY);
}

// The greatest float <= x: stored distance bounds stay bounds after rounding.
inline float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f : std::nextafter(f, -INFINITY);
}

}  // namespace ccd
