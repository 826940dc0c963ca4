#include "net/detweights.h"

#include <cmath>
#include <cstring>

#include "net/checkpoint/param_kind.h"

// The recipe is specified operation by operation in double; a fused multiply-add would
// round differently from numpy, so contraction stays off whatever the target flags.
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace bidacl::detweights {

using checkpoint::keyEndsWith;

uint64_t fnv1a64(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) h = (h ^ static_cast<uint8_t>(c)) * 0x100000001b3ull;
  return h;
}

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double gainFor(const std::string& key) {
  static const std::pair<const char*, double> kGains[] = {
      {"update_block.mask.2.weight", 25.0}, {"update_block.mask.2.bias", 25.0}, {"upsample_weight.2.weight", 10.0},
      {"upsample_weight.2.bias", 10.0},     {"classifier.weight", 300.0},       {"spx_gru.0.weight", 2.5},
      {"spx_gru.0.bias", 2.5},              {"spx.0.weight", 2.5},              {"spx.0.bias", 2.5},
  };
  for (const auto& [suffix, gain] : kGains)
    if (keyEndsWith(key, suffix)) return gain;
  return 1.0;
}

std::vector<float> values(const std::string& key, const ocl::Shape& shape) {
  int64_t count = 1, fanIn = 1;
  for (size_t i = 0; i < shape.size(); ++i) {
    count *= shape[i];
    if (i > 0) fanIn *= shape[i];
  }
  std::vector<float> out(static_cast<size_t>(count), 0.f);
  if (keyEndsWith(key, "num_batches_tracked")) return out;
  const uint64_t seed = fnv1a64(key);
  const double gain = gainFor(key);
  const bool weight = keyEndsWith(key, "weight");
  const double weightScale = std::sqrt(3.0 / static_cast<double>(fanIn));
  for (int64_t i = 0; i < count; ++i) {
    const double u = static_cast<double>(splitmix64(seed + static_cast<uint64_t>(i)) >> 11) * 0x1p-53;
    const double v = u * 2.0 - 1.0;
    double x;
    if (keyEndsWith(key, "running_mean")) x = 0.1 * v;
    else if (keyEndsWith(key, "running_var")) x = 1.0 + 0.5 * v;
    else if (weight && shape.size() >= 2) x = v * weightScale;
    else if (weight) x = 1.0 + 0.1 * v;
    else if (keyEndsWith(key, "bias")) x = 0.1 * v;
    else x = v;
    out[static_cast<size_t>(i)] = static_cast<float>(x * gain);
  }
  return out;
}

ref::HostTensor DeterministicWeights::fetch(const checkpoint::ParamSpec& spec) {
  if (!spec.read) return {};
  return ref::HostTensor(spec.shape, values(spec.keys.back(), spec.shape));
}

checkpoint::StateDict synthesize(const std::vector<checkpoint::ParamSpec>& specs) {
  checkpoint::StateDict sd;
  sd.file = "deterministic weights";
  sd.format = "synthesized (deterministic recipe)";
  sd.layout = "bare state dict";
  for (const auto& spec : specs)
    for (const auto& key : spec.keys) {
      if (keyEndsWith(key, "num_batches_tracked")) {
        const size_t n = static_cast<size_t>(ocl::shapeCount(spec.shape));
        sd.add(key, checkpoint::StoredTensor::dense(checkpoint::DType::Int64, spec.shape, std::vector<uint8_t>(n * 8, 0)));
      } else {
        sd.add(key, checkpoint::StoredTensor::fromFloats(spec.shape, values(key, spec.shape)));
      }
    }
  return sd;
}

}  // namespace bidacl::detweights
