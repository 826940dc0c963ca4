#include "video/cli/network_options.h"

#include "video/pipeline/run_settings.h"

namespace bidacl::cli {

std::vector<Option> networkOptions() {
  using pipeline::kDeterministicWeights, pipeline::kItersRange, pipeline::kWindowRange;
  return {
      {"weights", true, "", "checkpoint of the method's network (.pth or .safetensors): RAFT-Stereo, IGEV-Stereo, BiDAStereo, SEA-RAFT or RAFT",
       nonEmpty(), {}, {kDeterministicWeights}},
      {"stabilizer-weights", true, "", "BiDAStabilizer checkpoint of the +stabilizer methods", nonEmpty(), {}, {kDeterministicWeights}},
      {"iters", true, "", "refinement iterations (default: 32 for raftstereo and igevstereo, 20 for bidastereo and raft, 4 for searaft)",
       integer(kItersRange.low, kItersRange.high)},
      {"window", true, "", "frames per window (default: 50 for the stabilizer, 20 for bidastereo, where 0 = the whole sequence)",
       integer(kWindowRange.low, kWindowRange.high)},
      {"non-strict", false, "", "load a checkpoint that does not fit the network exactly, listing the problems", {}, {}, {kDeterministicWeights}},
      {kDeterministicWeights, false, "", "use the parity tests' deterministic weights (docs/release-conventions.md), not checkpoints"},
  };
}

pipeline::NetworkSettings networkSettings(const Args& args) {
  pipeline::NetworkSettings s;
  const bool deterministic = args.flag(pipeline::kDeterministicWeights), strict = !args.flag("non-strict");
  s.weights = {args.get("weights"), deterministic, strict, "--weights"};
  s.stabilizerWeights = {args.get("stabilizer-weights"), deterministic, strict, "--stabilizer-weights"};
  // The parser has checked the ranges (networkOptions).
  if (args.has("iters")) s.iters = args.getInt("iters");
  if (args.has("window")) s.window = args.getInt("window");
  return s;
}

}  // namespace bidacl::cli
