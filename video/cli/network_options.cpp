#include "video/cli/network_options.h"

#include <stdexcept>

namespace bidacl::cli {

std::vector<Option> networkOptions() {
  return {
      {"weights", true, "", "checkpoint of the method's network (.pth or .safetensors): RAFT-Stereo, IGEV-Stereo, BiDAStereo, SEA-RAFT or RAFT",
       nonEmpty(), {}, {"deterministic-weights"}},
      {"stabilizer-weights", true, "", "BiDAStabilizer checkpoint of the +stabilizer methods", nonEmpty(), {}, {"deterministic-weights"}},
      {"iters", true, "", "refinement iterations (default: 32 for raftstereo and igevstereo, 20 for bidastereo and raft, 4 for searaft)",
       integer(1, 1000)},
      {"window", true, "", "frames per window (default: 50 for the stabilizer, 20 for bidastereo, where 0 = the whole sequence)",
       integer(0, 100000)},
      {"non-strict", false, "", "load a checkpoint that does not fit the network exactly, listing the problems", {}, {}, {"deterministic-weights"}},
      {"deterministic-weights", false, "", "use the parity tests' deterministic weights (docs/release-conventions.md), not checkpoints"},
  };
}

pipeline::NetworkSettings networkSettings(const Args& args) {
  pipeline::NetworkSettings s;
  const bool deterministic = args.flag("deterministic-weights"), strict = !args.flag("non-strict");
  s.weights = {args.get("weights"), deterministic, strict, "--weights"};
  s.stabilizerWeights = {args.get("stabilizer-weights"), deterministic, strict, "--stabilizer-weights"};
  if (args.has("iters")) {
    s.iters = args.getInt("iters");
    if (s.iters < 1) throw std::invalid_argument("--iters must be at least 1, got " + args.get("iters"));
  }
  if (args.has("window")) {
    s.window = args.getInt("window");
    if (s.window < 0) throw std::invalid_argument("--window must be 0 or more, got " + args.get("window"));
  }
  return s;
}

}  // namespace bidacl::cli
