#pragma once
// What the network tests share: host ↔ device tensors, taps against golden tensors, and
// the checkpoint round trip (deterministic weights → state dict → safetensors → strict load).
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "net/taps.h"
#include "tests/golden.h"
#include "tests/support.h"

namespace bidacl::test {

// h on the device with the given shape (goldens add unit dimensions), or its own.
inline ocl::Tensor toDevice(ocl::Queue& q, const ref::HostTensor& h, ocl::Shape shape) {
  ocl::Tensor t(*q.runtime, std::move(shape));
  REQUIRE(t.count() == h.count());
  t.upload(q, h.data);
  return t;
}
inline ocl::Tensor toDevice(ocl::Queue& q, const ref::HostTensor& h) { return toDevice(q, h, h.shape); }

inline ref::HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t) { return {t.shape(), t.download(q)}; }

// The tensor tapped as `name`, on the host.
inline ref::HostTensor tapped(ocl::Queue& q, const net::Taps& taps, const std::string& name) {
  return toHost(q, taps.extract(q, name));
}

// The tap `name` against golden/<folder>/<name>.npy, where that file is there (a fresh
// clone has only the fixtures).
inline void checkTap(ocl::Queue& q, const net::Taps& taps, const std::string& folder, const std::string& name) {
  const ref::HostTensor g = golden(folder, name + ".npy");
  if (!g.data.empty()) checkParity(name, tapped(q, taps, name), g);
}

// The top-left h×w of a (1,3,H,W) image.
inline ref::HostTensor cropped(const ref::HostTensor& im, int h, int w) {
  ref::HostTensor r({1, 3, h, w});
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) r(0, c, y, x) = im(0, c, y, x);
  return r;
}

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

// The checkpoint round trip of a network: its synthesized state dict, loaded strictly,
// builds a network that computes exactly what the deterministic weights do (`output`
// runs one); the state dict of the network `other` is refused, naming each of `named`
// (say a missing, an unexpected and a mis-shaped key).
template <class Net>
void checkCheckpointRoundTrip(const std::string& name, const std::string& other,
                              const std::function<ref::HostTensor(const Net&)>& output,
                              const std::vector<std::string>& named) {
  TempDir dir;
  const checkpoint::StateDict sd = synthesizedCheckpoint(name, dir);
  checkpoint::CheckpointWeights fromFile(sd, true, name);
  const Net loaded(runtime(), checkpoint::ParamScope(fromFile));
  CHECK(fromFile.finish().ok());
  detweights::DeterministicWeights weights;
  const Net direct(runtime(), checkpoint::ParamScope(weights));
  CHECK(output(loaded).data == output(direct).data);

  const checkpoint::StateDict wrong = synthesizedCheckpoint(other, dir);
  checkpoint::CheckpointWeights strict(wrong, true, name);
  const std::string message = errorOf([&] {
    const Net net(runtime(), checkpoint::ParamScope(strict));
    strict.finish();
  });
  for (const auto& key : named) CHECK_MESSAGE(message.find(key) != std::string::npos, key << " is not named in: " << message);
  CHECK_THROWS_AS(strict.finish(), checkpoint::CheckpointError);
}

}  // namespace bidacl::test
