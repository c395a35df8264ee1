// Comparing fronts, to decide whether tracking the last front pays (thesis 3.5.1).
#include <algorithm>
#include <cstdint>
#include <iterator>

#include "ccd/front_list.h"

namespace ccd {

double front_change(const FrontList& previous, const FrontList& current) {
  if (current.empty()) return 0.0;
  auto key = [](const FrontNode& n) {
    // a and b are non-negative, so bit 63 is free to tell triangle pairs from node pairs.
    const std::uint64_t pair = (static_cast<std::uint64_t>(n.a) << 32) | static_cast<std::uint32_t>(n.b);
    return n.triangle_pair() ? pair | (std::uint64_t{1} << 63) : pair;
  };
  std::vector<std::uint64_t> p, c;
  p.reserve(previous.size());
  c.reserve(current.size());
  for (const FrontNode& n : previous) p.push_back(key(n));
  for (const FrontNode& n : current) c.push_back(key(n));
  std::sort(p.begin(), p.end());
  std::sort(c.begin(), c.end());
  std::vector<std::uint64_t> common;
  std::set_intersection(p.begin(), p.end(), c.begin(), c.end(), std::back_inserter(common));
  return 1.0 - static_cast<double>(common.size()) / static_cast<double>(c.size());
}

}  // namespace ccd
