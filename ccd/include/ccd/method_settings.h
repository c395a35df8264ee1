// Reading a method's "key=value" settings (MethodSettings), the same way for every method.
#pragma once

#include <string>

#include "ccd/bvh.h"

namespace ccd {

// "on", "true" or "1" / "off", "false" or "0"; throws std::invalid_argument naming the
// method, the key and the value otherwise.
bool setting_switch(const std::string& method, const std::string& key, const std::string& value);

// A number in [lo, hi]; throws std::invalid_argument naming the method, key and value.
double setting_number(const std::string& method, const std::string& key, const std::string& value, double lo,
                      double hi);

// A hierarchy split rule by name: "longest_axis" or "area_heuristic" (BvhOptions::Split);
// throws std::invalid_argument naming the method, key and value otherwise.
BvhOptions::Split setting_bvh_split(const std::string& method, const std::string& key, const std::string& value);

}  // namespace ccd
