#include "method_registry.h"

#include <stdexcept>

#include "ccd/rssca.h"
#include "ccd/rssca_toc.h"
#include "fast/fast_ca.h"
#include "fcl_ca.h"
#include "output_file.h"

namespace experiments {

const std::vector<MethodEntry>& method_registry() {
  static const std::vector<MethodEntry> registry = {
      {"rssca", "RSS-CA (thesis)", "RSS-CA: three-stage conservative advancement over RSS hierarchies (this suite's method)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<ccd::RssCa>(moving, fixed, ccd::rssca_options(settings));
       }},
      {"rssca-toc", "RSS-CA-ToC", "RSS-CA-ToC: best-first search over the RSS hierarchies' pairs by certified time of contact; each pair on its own time (the suite's best conservative method; ccd/README.md)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<ccd::RssCaToc>(moving, fixed, ccd::rssca_toc_options(settings));
       }},
      {"fcl", "FCL", "FCL 0.7 fcl::continuousCollide, conservative advancement: what a user of FCL gets (baselines/fcl)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<baselines::FclCa>(
             moving, fixed, baselines::fcl_ca_options(baselines::FclMode::continuous_collide, settings));
       }},
      {"fcl-oriented", "FCL oriented", "FCL 0.7 oriented mesh conservative advancement, FCL's best (baselines/fcl)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<baselines::FclCa>(moving, fixed,
                                                   baselines::fcl_ca_options(baselines::FclMode::oriented, settings));
       }},
      {"fast", "FAST-like", "FAST-like: CA over convex hull trees of a convex surface decomposition, closed 2-manifolds only (baselines/fast)",
       [](const ccd::Mesh& moving, const ccd::Mesh& fixed, const ccd::MethodSettings& settings) {
         return std::make_unique<fast::FastCa>(moving, fixed, fast::fast_options(settings));  // NotApplicable: edge counts
       }},
  };
  return registry;
}

std::string methods_csv() {
  std::string csv = "method,label,summary\n";
  for (const MethodEntry& m : method_registry()) csv += m.name + "," + csv_text(m.label) + "," + csv_text(m.summary) + "\n";
  return csv;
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
