// Query frames files (../shared/bench/frames/*.json, format in scenario.md).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "ccd/motion.h"

namespace experiments {

struct Frame {
  ccd::Pose fixed;
  ccd::LinearMotion moving;
};

struct FramesFile {
  std::string path;
  std::string scenario;
  double threshold = 1e-3;  // the file's own, when it names one
  std::vector<Frame> frames;
};

// Throws ccd::InputError naming the file, the frame and the field for anything malformed:
// not JSON, no frame list, a missing or non-numeric field, a quaternion that is not unit.
FramesFile load_frames(const std::string& path);

// One frame of such a file, as load_frames reads it (`where` names it in errors): what
// writes frames reads them back with it to ask about exactly what every reader will.
Frame read_frame(const nlohmann::json& frame, const std::string& where);

}  // namespace experiments
