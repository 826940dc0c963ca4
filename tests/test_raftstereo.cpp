// RAFT-Stereo (release configuration) against golden/raftstereo (deterministic weights,
// 4 iterations, 128×256), the checkpoint path, and sizes not divisible by 32.
#include <doctest/doctest.h>

#include "net/checkpoint/error.h"
#include "net/raftstereo/raft_stereo.h"
#include "tests/golden.h"
#include "tests/network_checks.h"

using namespace bidacl;

namespace {

constexpr int kGoldenIters = 4;

struct Inputs {
  ref::HostTensor left, right;
  bool ok() const { return !left.data.empty() && !right.data.empty(); }
};

Inputs goldenInputs() {
  return {test::golden("raftstereo", "image_left.npy"), test::golden("raftstereo", "image_right.npy")};
}

ref::HostTensor run(const net::RaftStereo& net, const Inputs& in, int iters, net::Tap tap = {}) {
  auto& q = test::runtime().queue(0);
  return test::toHost(q, net.forward(q, test::toDevice(q, in.left), test::toDevice(q, in.right), iters, tap));
}


}  // namespace

TEST_CASE("RAFT-Stereo reproduces every golden tensor") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  auto& q = test::runtime().queue(0);
  detweights::DeterministicWeights weights;
  const net::RaftStereo net(test::runtime(), checkpoint::ParamScope(weights));
  net::Taps taps;
  const ref::HostTensor flow = run(net, in, kGoldenIters, taps);
  test::checkParity("flow_up", flow, test::golden("raftstereo", "flow_up.npy"));
  for (const char* name : {"flow_low", "fnet_left", "fnet_right"}) test::checkTap(q, taps, "raftstereo", name);
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 2; ++k) test::checkTap(q, taps, "raftstereo", "cnet_l" + std::to_string(l) + "_" + std::to_string(k));
  CHECK(taps.names().size() == 9);
}

TEST_CASE("RAFT-Stereo loads a synthesized checkpoint strictly and refuses RAFT's") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  test::checkCheckpointRoundTrip<net::RaftStereo>(
      "raftstereo", "raft", [&](const net::RaftStereo& net) { return run(net, in, 2); },
      {"context_zqr_convs.0.weight",        // missing
       "update_block.gru.convz1.weight",    // unexpected
       "update_block.mask.2.weight"});      // mis-shaped
}

TEST_CASE("RAFT-Stereo pads to /32 and crops back") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  detweights::DeterministicWeights weights;
  const net::RaftStereo net(test::runtime(), checkpoint::ParamScope(weights));
  const ref::HostTensor flow = run(net, {test::cropped(in.left, 100, 250), test::cropped(in.right, 100, 250)}, 2);
  CHECK(flow.shape == ocl::Shape{1, 1, 100, 250});
  CHECK(test::allFinite(flow));
  auto& q = test::runtime().queue(0);
  CHECK(test::errorOf([&] {
          net.forward(q, ocl::Tensor(test::runtime(), {1, 3, 64, 64}), ocl::Tensor(test::runtime(), {2, 3, 64, 64}));
        }).find("one size") != std::string::npos);
}
