#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "net/checkpoint/state_dict.h"
#include "net/checkpoint/weight_source.h"

namespace bidacl::detweights {

// The deterministic weights (docs/release-conventions.md#deterministic-weights): every tensor a pure
// function of its full key and shape, bit-identical to the numpy recipe the golden tensors
// were computed with, so parity tests get those weights without storing any.
uint64_t fnv1a64(const std::string& text);
uint64_t splitmix64(uint64_t x);
// docs/release-conventions.md#gains: 1 unless the key ends with one of the listed suffixes.
double gainFor(const std::string& key);
// The float32 tensor for `key` (C order). num_batches_tracked is an int64 0 in the recipe;
// as a float it is 0 too.
std::vector<float> values(const std::string& key, const ocl::Shape& shape);

// Serves every declared tensor from the recipe. A tensor declared under several keys gets
// the values of the last, as PyTorch loading them in order would leave.
class DeterministicWeights : public checkpoint::WeightSource {
 public:
  ref::HostTensor fetch(const checkpoint::ParamSpec& spec) override;
};

// The state dict detweights.py's synthesize() makes for these declarations: each key its
// own tensor (num_batches_tracked int64, all else float32), in declaration order.
checkpoint::StateDict synthesize(const std::vector<checkpoint::ParamSpec>& specs);

}  // namespace bidacl::detweights
