#pragma once
#include <string>
#include <vector>

#include "net/checkpoint/param_kind.h"
#include "net/reference/host_tensor.h"

namespace bidacl::checkpoint {

// One tensor a network declares while it builds its layers. Usually one key; several
// when the state dict lists one module under several names (a residual block's `norm3`
// that is also `downsample.1`): PyTorch loads them in order, so the LAST key's values
// are the ones in effect (docs/release-conventions.md#shared-state-dict-keys).
struct ParamSpec {
  std::vector<std::string> keys;
  ocl::Shape shape;  // {} for a 0-d tensor
  ParamKind kind = ParamKind::Learnable;
  bool read = true;  // false: present in state dicts but never used (num_batches_tracked)
};

// Where a network's weights come from: a checkpoint, the deterministic recipe
// (docs/release-conventions.md#deterministic-weights), or a recorder that only notes what was declared
// (the model registry).
class WeightSource {
 public:
  virtual ~WeightSource() = default;
  // The float32 values (C order) for `spec`; an empty tensor when !spec.read.
  virtual ref::HostTensor fetch(const ParamSpec& spec) = 0;
};

// The names of one module inside a network: layers ask their scope for their tensors
// by local name; nested modules get sub-scopes, as PyTorch builds dotted keys.
class ParamScope {
 public:
  explicit ParamScope(WeightSource& source, const std::string& prefix = "");

  // The module `name` inside this one ("layer1", "0"); dotted paths are fine.
  ParamScope sub(const std::string& name) const;
  // One module the state dict lists under several names, loaded in this order (the
  // last wins): scope.aliased({"norm3", "downsample.1"}).
  ParamScope aliased(const std::vector<std::string>& names) const;

  // A tensor the network reads; its kind (learnable / running statistic) follows the key.
  ref::HostTensor get(const std::string& name, ocl::Shape shape) const;
  // A state-dict entry the network never reads (num_batches_tracked), declared so that
  // strict loading expects it.
  void expectUnused(const std::string& name, ocl::Shape shape = {}) const;

 private:
  ParamSpec spec(const std::string& name, ocl::Shape shape) const;
  WeightSource* source_;
  std::vector<std::string> prefixes_;  // one per alias, each "" or ending with '.'
};

}  // namespace bidacl::checkpoint
