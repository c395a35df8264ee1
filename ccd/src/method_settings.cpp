#include "ccd/method_settings.h"

#include <stdexcept>

namespace ccd {

bool setting_switch(const std::string& method, const std::string& key, const std::string& value) {
  if (value == "on" || value == "1" || value == "true") return true;
  if (value == "off" || value == "0" || value == "false") return false;
  throw std::invalid_argument(method + " setting " + key + "=" + value + ": expected on or off");
}

double setting_number(const std::string& method, const std::string& key, const std::string& value, double lo,
                      double hi) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(x >= lo && x <= hi))
    throw std::invalid_argument(method + " setting " + key + "=" + value + ": expected a number in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

BvhOptions::Split setting_bvh_split(const std::string& method, const std::string& key, const std::string& value) {
  if (value == "longest_axis") return BvhOptions::Split::longest_axis;
  if (value == "area_heuristic") return BvhOptions::Split::area_heuristic;
  throw std::invalid_argument(method + " setting " + key + "=" + value + ": expected longest_axis or area_heuristic");
}

}  // namespace ccd
