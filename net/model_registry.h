#pragma once
#include <functional>
#include <string>
#include <vector>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/state_dict.h"
#include "net/checkpoint/weight_source.h"
#include "cl/runtime.h"

namespace bidacl::net {

using checkpoint::ParamScope;
using checkpoint::ParamSpec;

// Notes every tensor a network declares (serving zeros), so the key set and shapes of a
// network come from its layer definitions, never from a hand-typed list.
class ParamRecorder : public checkpoint::WeightSource {
 public:
  ref::HostTensor fetch(const ParamSpec& spec) override;
  const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  std::vector<ParamSpec> specs_;
};

// A supported network: `declare` builds the network on `rt` with its parameters served by
// a scope: the same code path that loads a checkpoint or the deterministic weights.
struct NetworkDescription {
  std::string name;     // as the CLI and the golden data's folders name it: "raft", "bidastereo", …
  std::string summary;
  std::function<void(ocl::Runtime& rt, const ParamScope&)> declare;
};

struct NetworkParams {
  std::vector<ParamSpec> specs;
  size_t keys() const;          // distinct state-dict keys
  int64_t learnable() const;    // parameters, shared tensors once (docs/release-conventions.md#parameter-counts)
  const ParamSpec* find(const std::string& key) const;
};
NetworkParams declaredParams(const NetworkDescription& net, ocl::Runtime& rt);

// How well a checkpoint fits one network.
struct NetworkMatch {
  const NetworkDescription* network = nullptr;
  checkpoint::LoadReport report;
  double score() const;  // matched keys / (declared + unexpected): 1 for an exact fit
};

class ModelRegistry {
 public:
  // The networks implemented in net/, each registered by its own declare function.
  static const ModelRegistry& builtin();

  void add(NetworkDescription net);
  const std::vector<NetworkDescription>& networks() const { return networks_; }
  const NetworkDescription* find(const std::string& name) const;
  // Every network compared with the state dict, best fit first.
  std::vector<NetworkMatch> match(const checkpoint::StateDict& sd, ocl::Runtime& rt) const;

 private:
  std::vector<NetworkDescription> networks_;
};

}  // namespace bidacl::net
