// The "drop" scenario (the thesis' dynamic simulation, its Table 4.2): a copy of the model
// falls under gravity onto a fixed copy, drop after drop, the fixed copy turned a little
// each time. Every simulation step asks for the first contact inside the step; at contact
// an impulse (restitution, normal from the closest points) sends the body on. The steps
// are recorded as query frames, so every method is timed on the same sequence of queries
// whatever its own answers would have done to the trajectory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ccd/mesh.h"
#include "reference.h"

namespace experiments {

struct DropSettings {
  std::uint32_t seed = 1;
  int drops = 200;
  int max_steps = 60;          // per drop
  int max_contacts = 3;        // a drop ends after this many impacts
  double step_seconds = 1.0 / 60.0;
  double gravity = 981.0;      // units / s^2: the model is 100 units across, read as centimetres
  double height = 120.0;       // start height of the moving origin above the fixed one
  double jitter = 10.0;        // horizontal offset, uniform in [-jitter, jitter] per axis
  double max_spin = 2.0;       // initial angular speed, uniform in [0, max_spin] rad/s
  double restitution = 0.5;
  double threshold = 1e-3;     // contact distance
};

// What a simulation writes: the frames file text (scenario.md's format, plus each frame's
// drop and step), and the reference answer of every frame, in order.
struct DropRun {
  std::string frames_json;
  std::vector<ReferenceAnswer> references;
};

// Simulates every drop with the reference oracle as the contact finder (independent of
// the methods under test). Each step's query is its frame as the file gives it back
// (read_frame), so the oracle's answer that steered the step is the frame's reference,
// the one ccd-reference computes from the file. `progress` is called after each drop.
DropRun simulate_drops(const ccd::Mesh& mesh, const DropSettings& settings,
                       void (*progress)(int drop, int drops, long frames) = nullptr);

}  // namespace experiments
