// RAFT (large) against golden/raft (deterministic weights, 4 iterations, 128×256), the
// checkpoint path, and inputs below the release's minimum size.
#include <doctest/doctest.h>

#include "net/checkpoint/error.h"
#include "net/raft/raft.h"
#include "tests/golden.h"
#include "tests/network_checks.h"

using namespace bidacl;

namespace {

constexpr int kGoldenIters = 4;

struct Inputs {
  ref::HostTensor image1, image2;
  bool ok() const { return !image1.data.empty() && !image2.data.empty(); }
};

Inputs goldenInputs() { return {test::golden("raft", "image1.npy"), test::golden("raft", "image2.npy")}; }

ref::HostTensor run(const net::Raft& raft, const Inputs& in, int iters, net::Tap tap = {}) {
  auto& q = test::runtime().queue(0);
  return test::toHost(q, raft.forward(q, test::toDevice(q, in.image1), test::toDevice(q, in.image2), iters, tap));
}


}  // namespace

TEST_CASE("RAFT reproduces every golden tensor") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  auto& q = test::runtime().queue(0);
  detweights::DeterministicWeights weights;
  const net::Raft raft(test::runtime(), checkpoint::ParamScope(weights));
  net::Taps taps;
  const ref::HostTensor flow = run(raft, in, kGoldenIters, taps);
  test::checkParity("flow_up", flow, test::golden("raft", "flow_up.npy"));
  for (const char* name : {"flow_low", "fnet1", "fnet2", "cnet"}) test::checkTap(q, taps, "raft", name);
  CHECK(taps.names().size() == 4);
}

TEST_CASE("RAFT's two correlation stores give the golden flow") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  detweights::DeterministicWeights weights;
  const ref::HostTensor golden = test::golden("raft", "flow_up.npy");
  for (auto mode : {net::RaftCorrelation::Volume, net::RaftCorrelation::Features}) {
    CAPTURE(static_cast<int>(mode));
    const net::Raft raft(test::runtime(), checkpoint::ParamScope(weights), mode);
    test::checkParity(mode == net::RaftCorrelation::Volume ? "flow_up (volume)" : "flow_up (features)",
                      run(raft, in, kGoldenIters), golden);
  }
  CHECK(net::Raft::volumeFits(32, 64));     // 256×512
  CHECK(!net::Raft::volumeFits(90, 160));  // 720×1280
}

TEST_CASE("RAFT loads a synthesized checkpoint strictly and refuses RAFT-Stereo's") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  test::checkCheckpointRoundTrip<net::Raft>("raft", "raftstereo", [&](const net::Raft& raft) { return run(raft, in, 2); },
                                            {"update_block.gru.convz1.weight",        // missing
                                             "context_zqr_convs.0.weight",            // unexpected
                                             "update_block.encoder.convc1.weight"});  // mis-shaped
}

TEST_CASE("RAFT pads inputs below 128x128 and odd sizes, never NaN") {
  const Inputs in = goldenInputs();
  if (!in.ok()) return;
  detweights::DeterministicWeights weights;
  const net::Raft raft(test::runtime(), checkpoint::ParamScope(weights));
  for (const auto& [h, w] : {std::pair<int, int>{60, 90}, {100, 124}, {128, 250}}) {
    CAPTURE(h);
    CAPTURE(w);
    const ref::HostTensor flow = run(raft, {test::cropped(in.image1, h, w), test::cropped(in.image2, h, w)}, 2);
    CHECK(flow.shape == ocl::Shape{1, 2, h, w});
    CHECK(test::allFinite(flow));
  }
  const ops::Padding p = net::Raft::padding(60, 90);
  CHECK(p.top == 34);
  CHECK(p.bottom == 34);
  CHECK(p.left == 19);
  CHECK(p.right == 19);
  const ops::Padding q = net::Raft::padding(130, 250);  // InputPadder: 6 rows, 6 columns
  CHECK((q.top == 3 && q.bottom == 3 && q.left == 3 && q.right == 3));
  auto& queue = test::runtime().queue(0);
  CHECK(test::errorOf([&] {
          raft.forward(queue, ocl::Tensor(test::runtime(), {1, 3, 64, 64}), ocl::Tensor(test::runtime(), {1, 3, 64, 32}));
        }).find("one size") != std::string::npos);
}
