// The bench scenes: conformance Scenes (the same harness renders, times and
// compares them), larger than the conformance corpus and each stressing one
// part of the pipeline.
#pragma once

#include "scene.h"

#include <string>
#include <vector>

struct BenchScene {
  Scene scene;
  std::string what;  // one line for the legend
  // A feature-off scene names the scene it is measured against: the same
  // frame with the feature absent (or, for the depth pair, present), so
  // their time ratio is what the feature costs.
  std::string baseline;
  // Whether the pair must render the same colours (a disabled feature that
  // changes nothing); false where the feature changes the picture.
  bool same_image_as_baseline = false;
};

std::vector<BenchScene> bench_scenes();
