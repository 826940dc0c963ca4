#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace bidacl::demo {

struct DemoOptions {
  std::string out = "bidacl-demo";
  int frames = 12;
  int height = 160, width = 320;
  uint64_t seed = 1;
  std::string device;  // as --device takes it
  bool quiet = false;  // no progress on stderr
};

// What the demo found, for its caller and tests.
struct DemoSummary {
  double invalidShare = 0;  // of raw SGBM's pixels, 0..1
  std::string headline;     // the short table (demo/headline.h)
};

// The built-in default: renders a procedural stereo sequence with exact ground truth
// into OUT/data, runs raw SGBM (OUT/sgbm) and SGBM with the bidirectional alignment
// filter (OUT/sgbm+filter), scores the filter against its own input (SGBM with its
// holes filled) and writes OUT/metrics.json, OUT/metrics.csv (every metric) and
// OUT/compare.png. What it prints goes to `report`.
DemoSummary runDemo(const DemoOptions& options, std::FILE* report);

}  // namespace bidacl::demo
