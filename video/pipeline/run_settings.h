#pragma once
#include <string>

#include "video/pipeline/network_weights.h"

namespace bidacl::pipeline {

// The ranges of the network settings, one table for the command line's options
// (video/cli/network_options.cpp) and Python's keywords (python/module.cpp).
struct IntegerRange {
  const char* option;
  int low, high;
};
inline constexpr IntegerRange kItersRange{"--iters", 1, 1000};
inline constexpr IntegerRange kWindowRange{"--window", 0, 100000};  // 0: the whole sequence (BiDAStereo)
inline constexpr IntegerRange kStabilizeWindowRange{"--window", 3, 100000};  // bidacl stabilize
// The option that replaces every checkpoint, so excludes them and --non-strict.
inline constexpr const char* kDeterministicWeights = "deterministic-weights";

// Throws std::invalid_argument when `value` is outside `range`, with the message the
// command line gives: "--iters: got '0', expected an integer in [1, 1000]".
void checkRange(const IntegerRange& range, int value);
// Throws std::invalid_argument when deterministic weights come with a checkpoint or with
// non-strict loading, with the message the command line gives: "--weights excludes
// --deterministic-weights".
void checkWeightChoice(const WeightChoice& choice);

}  // namespace bidacl::pipeline
