#include "net/checkpoint/checkpoint_weights.h"

#include <cmath>
#include <unordered_set>

#include "net/checkpoint/error.h"

namespace bidacl::checkpoint {

std::string LoadReport::describe() const {
  std::string r = std::to_string(matched) + " of " + std::to_string(declared) + " keys match";
  if (ok()) return r + " exactly\n";
  r += "; " + std::to_string(missing.size()) + " missing, " + std::to_string(unexpected.size()) + " unexpected, " +
       std::to_string(mismatched.size()) + " with another shape\n";
  for (const auto& p : missing) r += "  missing     " + p.key + " (" + shapeText(p.expected) + ")\n";
  for (const auto& p : unexpected) r += "  unexpected  " + p.key + " (" + shapeText(p.found) + ")\n";
  for (const auto& p : mismatched)
    r += "  shape       " + p.key + ": expected " + shapeText(p.expected) + ", found " + shapeText(p.found) + "\n";
  return r;
}

LoadReport compareKeys(const std::vector<ParamSpec>& declared, const StateDict& sd, const std::string& network) {
  LoadReport r;
  r.file = sd.file;
  r.network = network;
  std::unordered_set<std::string> keys;
  for (const auto& spec : declared)
    for (const auto& key : spec.keys) {
      if (!keys.insert(key).second) continue;
      const StoredTensor* t = sd.find(key);
      if (!t) r.missing.push_back({key, spec.shape, {}});
      else if (t->shape() != spec.shape) r.mismatched.push_back({key, spec.shape, t->shape()});
      else ++r.matched;
    }
  r.declared = keys.size();
  for (const auto& nt : sd.tensors())
    if (!keys.count(nt.key)) r.unexpected.push_back({nt.key, {}, nt.tensor.shape()});
  return r;
}

CheckpointWeights::CheckpointWeights(const StateDict& sd, bool strict, std::string network)
    : sd_(sd), strict_(strict), network_(std::move(network)) {}

ref::HostTensor CheckpointWeights::fetch(const ParamSpec& spec) {
  requested_.push_back(spec);
  if (!spec.read) return {};
  const StoredTensor* chosen = nullptr;
  std::string chosenKey;
  for (const auto& key : spec.keys) {
    const StoredTensor* t = sd_.find(key);
    if (t && t->shape() == spec.shape) {
      chosen = t;
      chosenKey = key;
    }
  }
  if (!chosen) return ref::HostTensor(spec.shape);
  std::vector<float> values = chosen->toFloat();
  // A NaN or infinite weight spreads through every output it touches; refuse it here,
  // where the tensor and the element can still be named.
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw CheckpointError(sd_.file, chosenKey + " holds " + std::to_string(values[i]) + " at element " +
                                          std::to_string(i) + " (flat index of shape " + shapeText(spec.shape) +
                                          "): weights must be finite");
  return ref::HostTensor(spec.shape, std::move(values));
}

LoadReport CheckpointWeights::finish() const {
  LoadReport r = compareKeys(requested_, sd_, network_);
  if (strict_ && !r.ok()) throw CheckpointError(sd_.file, "does not fit" + (network_.empty() ? "" : " " + network_) +
                                                        " (--non-strict loads it anyway): " + r.describe());
  return r;
}

}  // namespace bidacl::checkpoint
