#pragma once
// What the network tests share: host ↔ device tensors, and the checkpoint round trip
// (deterministic weights → state dict → safetensors → strict load).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "tests/support.h"

namespace bidacl::test {

inline ocl::Tensor toDevice(ocl::Queue& q, const ref::HostTensor& h) {
  ocl::Tensor t(*q.runtime, h.shape);
  t.upload(q, h.data);
  return t;
}

inline ref::HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t) { return {t.shape(), t.download(q)}; }

inline bool allFinite(const ref::HostTensor& t) {
  for (float v : t.data)
    if (!std::isfinite(v)) return false;
  return true;
}

// The state dict detweights.py would save for the registered network `name`, written as
// safetensors into `dir` and read back.
inline checkpoint::StateDict synthesizedCheckpoint(const std::string& name, const TempDir& dir) {
  const net::NetworkDescription* net = net::ModelRegistry::builtin().find(name);
  REQUIRE_MESSAGE(net, name << " is not registered");
  const std::string path = dir / (name + ".safetensors");
  checkpoint::writeSafetensors(detweights::synthesize(net::declaredParams(*net, runtime()).specs), path);
  return checkpoint::loadStateDict(path);
}

}  // namespace bidacl::test
