#include "output_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "ccd/mesh.h"

namespace experiments {

void write_whole_file(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial);
    out << text;
    out.close();
    if (!out) {
      std::remove(partial.c_str());
      throw ccd::InputError(path + ": cannot write");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) throw ccd::InputError(path + ": cannot write");
}

std::string csv_text(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  return text;
}

}  // namespace experiments
