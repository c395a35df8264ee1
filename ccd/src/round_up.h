// Single precision that never rounds a bound down. Internal to the library.
#pragma once

#include <cstdint>
#include <cstring>

namespace ccd {

// The neighbouring float of f, one unit in the last place towards +infinity (`up`) or
// -infinity, as std::nextafter for a finite f or one at the end it steps away from (no
// call into libm: the search rounds two bounds every pair it puts to wait). Steps on the
// bit pattern, which orders floats of one sign by magnitude: -0 steps down to the
// smallest negative, +infinity down to the largest float.
inline float next_float(float f, bool up) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  const bool negative = (bits >> 31) != 0;
  if (f == 0.0f) bits = up ? 1u : 0x80000001u;
  else bits = (up != negative) ? bits + 1 : bits - 1;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The least float >= x: stored radii and lengths stay bounds after rounding.
inline float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f : next_float(f, true);
}

// The greatest float <= x: stored distance bounds stay bounds after rounding.
inline float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) <= x ? f : next_float(f, false);
}

}  // namespace ccd
