// Every method of the suite by name. Adding a method: one entry in method_registry.cpp.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ccd/mesh.h"
#include "ccd/method.h"

namespace experiments {

struct MethodEntry {
  std::string name;
  std::string label;    // short display name for tables and figures (methods.csv)
  std::string summary;
  // Throws ccd::NotApplicable when the method does not apply to the models (with why),
  // std::invalid_argument for a bad setting.
  std::function<std::unique_ptr<ccd::CcdMethod>(const ccd::Mesh& moving, const ccd::Mesh& fixed,
                                                const ccd::MethodSettings& settings)>
      make;
};

const std::vector<MethodEntry>& method_registry();

// methods.csv: `method,label,summary`, one row per method in registry order (csv_text fields).
std::string methods_csv();

// Throws std::invalid_argument for a name not in the registry (the message lists them).
const MethodEntry& find_method(const std::string& name);

}  // namespace experiments
