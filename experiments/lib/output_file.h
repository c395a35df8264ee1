// Output files are written whole or not at all: a run that stops half-way leaves no
// half-written CSV behind.
#pragma once

#include <string>

namespace experiments {

// Writes `text` to `path` through a temporary file renamed into place; '-' writes to
// standard output. Throws ccd::InputError naming the path when it cannot be written.
void write_whole_file(const std::string& path, const std::string& text);

// Free text in a CSV field: the suite's CSVs quote nothing, so commas become semicolons.
std::string csv_text(std::string text);

}  // namespace experiments
