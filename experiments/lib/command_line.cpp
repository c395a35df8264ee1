#include "command_line.h"

#include <cmath>
#include <stdexcept>

namespace experiments {

double positive_number(const std::string& flag, const std::string& text) {
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(x) && x > 0.0) return x;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + " expects a positive number, got '" + text + "'");
}

long positive_count(const std::string& flag, const std::string& text) {
  try {
    std::size_t used = 0;
    const long n = std::stol(text, &used);
    if (used == text.size() && n >= 1) return n;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + " expects a whole number of at least 1, got '" + text + "'");
}

}  // namespace experiments
