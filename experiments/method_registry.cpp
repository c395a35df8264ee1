#include "method_registry.h"

#include <stdexcept>

#include "ccd/rssca.h"

namespace experiments {

const std::vector<MethodEntry>& method_registry() {
  static const std::vector<MethodEntry> registry = {
      {"rssca", "RSS-CA: three-stage conservative advancement over RSS hierarchies (this suite's method)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<ccd::RssCa>(moving, fixed, ccd::rssca_options(settings));
       }},
  };
  return registry;
}

const MethodEntry& find_method(const std::string& name) {
  std::string known;
  for (const MethodEntry& m : method_registry()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw std::invalid_argument("unknown method '" + name + "' (known: " + known + ")");
}

}  // namespace experiments
