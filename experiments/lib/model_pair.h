// The models of a run, loaded the way every tool loads them.
#pragma once

#include <string>

#include "ccd/mesh.h"

namespace experiments {

// load_mesh, then scenario.md's normalisation unless `normalize` is false. Triangles without
// area are kept and counted on standard error.
ccd::Mesh load_model(const std::string& path, bool normalize);

// The moving and the fixed model; the fixed one is the moving one (the same object, so a
// method can share its structures) when no other file is named, as in the shoot scenario.
class ModelPair {
 public:
  ModelPair(const std::string& moving_path, const std::string& fixed_path, bool normalize);
  ModelPair(const ModelPair&) = delete;
  ModelPair& operator=(const ModelPair&) = delete;

  const ccd::Mesh& moving() const { return moving_; }
  const ccd::Mesh& fixed() const { return same_ ? moving_ : fixed_; }

 private:
  ccd::Mesh moving_;
  bool same_;
  ccd::Mesh fixed_;
};

}  // namespace experiments
