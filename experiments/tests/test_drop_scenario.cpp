// The drop's own reference answers are those ccd-reference computes from its frames file.
#include <gtest/gtest.h>

#include <filesystem>

#include "drop_scenario.h"
#include "frames.h"
#include "output_file.h"
#include "reference.h"
#include "test_support.h"

namespace experiments {
namespace {

TEST(DropScenario, ItsReferencesAreTheFramesFilesReferences) {
  DropSettings settings;
  settings.drops = 3;
  const ccd::Mesh torus = ccd_test::torus_mesh(30.0, 10.0, 24, 12);
  const DropRun run = simulate_drops(torus, settings);

  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "drop-torus.json";
  write_whole_file(path.string(), run.frames_json);
  const FramesFile file = load_frames(path.string());
  ASSERT_EQ(file.frames.size(), run.references.size());
  ReferenceOracle oracle(torus, torus);
  const std::vector<ReferenceAnswer> again =
      reference_answers(oracle, file.frames, file.frames.size(), file.threshold);
  int contacts = 0;
  for (std::size_t k = 0; k < again.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(run.references[k].t_thr, again[k].t_thr);
    EXPECT_EQ(run.references[k].t_touch, again[k].t_touch);
    EXPECT_EQ(run.references[k].distance_calls, again[k].distance_calls);
    contacts += again[k].t_thr >= 0.0 ? 1 : 0;
  }
  EXPECT_GT(contacts, 0) << "no step of the three drops reaches the fixed torus";
}

}  // namespace
}  // namespace experiments
