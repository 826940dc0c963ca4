#include "video/pipeline/run_settings.h"

#include <stdexcept>

namespace bidacl::pipeline {

void checkRange(const IntegerRange& range, int value) {
  if (value < range.low || value > range.high)
    throw std::invalid_argument(std::string(range.option) + ": got '" + std::to_string(value) +
                                "', expected an integer in [" + std::to_string(range.low) + ", " +
                                std::to_string(range.high) + "]");
}

void checkWeightChoice(const WeightChoice& choice) {
  if (!choice.deterministic) return;
  const std::string excludes = std::string(" excludes --") + kDeterministicWeights;
  if (!choice.file.empty()) throw std::invalid_argument(choice.option + excludes);
  if (!choice.strict) throw std::invalid_argument("--non-strict" + excludes);
}

}  // namespace bidacl::pipeline
