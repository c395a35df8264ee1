// Numbers from the command lines of the suite's tools, read the same way everywhere.
#pragma once

#include <string>

namespace experiments {

// A finite number > 0; throws std::invalid_argument "FLAG expects a positive number, got 'TEXT'".
double positive_number(const std::string& flag, const std::string& text);

// A whole number >= 1; throws std::invalid_argument naming the flag and the text.
long positive_count(const std::string& flag, const std::string& text);

}  // namespace experiments
