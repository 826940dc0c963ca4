// BiDAStabilizer against golden/bidastabilizer, stabilizer_batch and stabilizer_windows
// (the release with the deterministic weights, its SEA-RAFT normalising with
// each call's batch statistics), and loading checkpoints strictly.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "net/windows.h"
#include "net/ops/elementwise.h"
#include "tests/golden.h"
#include "tests/network_checks.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

using test::toHost;

// Frames (T,C,H,W) of a golden (…,T,C,H,W).
ocl::Tensor frames(ocl::Queue& q, const ref::HostTensor& h, int64_t channels) {
  const int64_t H = h.dim(-2), W = h.dim(-1);
  return test::toDevice(q, h, {h.count() / (channels * H * W), channels, H, W});
}

const net::BiDAStabilizer& stabilizer() {
  static detweights::DeterministicWeights weights;
  static const net::BiDAStabilizer model(test::runtime(), checkpoint::ParamScope(weights));
  return model;
}

struct Case {
  ref::HostTensor video, disp, output;
  bool ok() const { return !video.data.empty() && !disp.data.empty() && !output.data.empty(); }
};
Case goldenCase(const std::string& folder) {
  return {test::golden(folder, "input_video.npy"), test::golden(folder, "input_disp.npy"),
          test::golden(folder, "output.npy")};
}

// The end-to-end goldens (video → output) go through the flows, and with these weights
// that computation is ill-conditioned at the level of float rounding: flipping the last
// bit of half the input pixels (a relative change of 6e-8) moves SEA-RAFT-S's flows by
// 3–6e-5 of their range and the stabilizer's output by 2.6–4e-4 of its range, at a few
// disparity edges where the alignments sample steep slopes. Our flows differ from the
// release's by 4.4e-5 and the outputs by 2.8–4.4e-4: the same spread, which no float32
// implementation that does not reproduce the release's every summation order can avoid.
// The conditioning test below measures it, so the 1e-4 bar is checked where it is
// meaningful (the stabilizer on the release's flows; our flows against the release's)
// and these outputs are held to 1e-3: far below what a wrong window, keep rule, padding
// or flow direction gives (errors of whole pixels).
struct EndToEnd {
  const char* folder;
  int kernelSize;  // 0: forward (one window), else forwardBatch
};
const EndToEnd kEndToEnd[] = {{"bidastabilizer", 0}, {"stabilizer_batch", 50}, {"stabilizer_windows", 4}};

// Our output and the golden one for a case, computed once per process (empty without data).
const std::pair<ref::HostTensor, ref::HostTensor>& endToEnd(const EndToEnd& e) {
  static std::map<std::string, std::pair<ref::HostTensor, ref::HostTensor>> done;
  if (auto it = done.find(e.folder); it != done.end()) return it->second;
  const Case c = goldenCase(e.folder);
  auto& result = done[e.folder];
  if (!c.ok()) return result;
  auto& q = test::runtime().queue(0);
  const ocl::Tensor video = frames(q, c.video, 3), disp = frames(q, c.disp, 1);
  const ocl::Tensor out = e.kernelSize ? stabilizer().forwardBatch(q, video, disp, e.kernelSize)
                                       : stabilizer().forward(q, video, disp);
  CHECK(out.shape() == disp.shape());  // exactly T frames, cropped back
  result = {toHost(q, out), c.output};
  return result;
}

}  // namespace

TEST_CASE("the temporal part on the release's flows reproduces every golden stage") {
  const auto disp = test::golden("bidastabilizer", "input_disp.npy");
  const auto fwd = test::golden("bidastabilizer", "flow_forward.npy"), bwd = test::golden("bidastabilizer", "flow_backward.npy");
  const auto output = test::golden("bidastabilizer", "output.npy");
  if (disp.data.empty() || fwd.data.empty() || bwd.data.empty() || output.data.empty()) return;
  auto& q = test::runtime().queue(0);
  const net::BiDAStabilizer::Flows flows{frames(q, fwd, 2), frames(q, bwd, 2)};
  net::Taps taps;
  const ocl::Tensor out = stabilizer().stabilize(q, frames(q, disp, 1), flows, taps);
  test::checkParity("output", toHost(q, out), output);
  test::checkTap(q, taps, "bidastabilizer", "feat_extract_input");
  for (const std::string name : {"feat_extract_output", "backward_states", "forward_states"}) {
    const auto golden = test::golden("bidastabilizer", name + "_c8.npy");  // channels 0..7
    if (!golden.data.empty()) test::checkParity(name + "_c8", toHost(q, taps.extract(q, name).channels(0, 8)), golden);
  }
}

TEST_CASE("flows: SEA-RAFT-S with batch statistics between neighbouring frames, both directions") {
  const auto video = test::golden("bidastabilizer", "input_video.npy");
  const auto fwd = test::golden("bidastabilizer", "flow_forward.npy"), bwd = test::golden("bidastabilizer", "flow_backward.npy");
  if (video.data.empty() || fwd.data.empty() || bwd.data.empty()) return;
  auto& q = test::runtime().queue(0);
  const net::BiDAStabilizer::Flows flows = stabilizer().flows(q, frames(q, video, 3));
  test::checkParity("flow_forward", toHost(q, flows.forward), fwd);
  test::checkParity("flow_backward", toHost(q, flows.backward), bwd);

  // The correlation path 720p frames take gives the same flows.
  detweights::DeterministicWeights weights;
  const net::SeaRaft raft(test::runtime(), checkpoint::ParamScope(weights).sub("raft.model"),
                          net::NormKind::BatchStatistics, net::CorrPath::Features);
  const ocl::Tensor v = frames(q, video, 3);
  const ocl::Tensor pair = raft.normalizedPair(q, v.items(0, 1), v.items(1, 1));
  ocl::Tensor flow(test::runtime(), {1, 2, v.dim(2), v.dim(3)});
  raft.flow(q, pair, raft.features(q, pair.channels(0, 3)), raft.features(q, pair.channels(3, 3)), 4, flow);
  const int64_t n = flow.count();
  test::checkParity("flow_backward[0] (features path)", toHost(q, flow),
                    ref::HostTensor(flow.shape(), std::vector<float>(bwd.data.begin(), bwd.data.begin() + n)));
}

TEST_CASE("end to end: forward, forwardBatch with padding, over several windows (structure, 1e-3)") {
  for (const EndToEnd& e : kEndToEnd) {
    const auto& [ours, golden] = endToEnd(e);
    if (!golden.data.empty()) test::checkParity(std::string(e.folder) + " output (structure)", ours, golden, 1e-3);
  }
}

TEST_CASE("forwardBatch passes a trailing window of fewer than 3 frames through and emits exactly T frames") {
  // T = 6, K = 4: windows at 0, 2, 4; the last (frames 4–5) is shorter than 3 and starts
  // inside frames already kept, where the release emits a seventh frame.
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  const int64_t T = 6, H = 64, W = 64;
  std::vector<float> video(T * 3 * H * W), disp(T * H * W);
  for (size_t i = 0; i < video.size(); ++i) video[i] = static_cast<float>((i * 2654435761u) % 256);
  for (size_t i = 0; i < disp.size(); ++i) disp[i] = -static_cast<float>(i % 97) * 0.1f;
  ocl::Tensor v(rt, {T, 3, H, W}), d(rt, {T, 1, H, W});
  v.upload(q, video);
  d.upload(q, disp);
  const ocl::Tensor out = stabilizer().forwardBatch(q, v, d, 4);
  REQUIRE(out.shape() == d.shape());
  const auto o = out.download(q);
  // Frames 0–2 come from the first window, 3–4 from the second; the third (frames 4–5)
  // is not run and provides frame 5, the input itself.
  const net::WindowPlan plan = net::stabilizerWindows(T, 4);
  REQUIRE(plan.windows.size() == 3);
  REQUIRE(!plan.windows.back().run);
  REQUIRE(plan.windows.back().emit == std::vector<int>{5});
  for (int f : plan.windows.back().emit)
    for (int64_t k = 0; k < H * W; ++k) REQUIRE(o[f * H * W + k] == disp[f * H * W + k]);
}

TEST_CASE("a synthesized stabilizer checkpoint loads strictly; another network's is refused") {
  auto& rt = test::runtime();
  const auto* network = net::ModelRegistry::builtin().find("bidastabilizer");
  REQUIRE(network);
  const checkpoint::StateDict synthesized = detweights::synthesize(net::declaredParams(*network, rt).specs);
  test::TempDir dir;
  checkpoint::writeSafetensors(synthesized, dir / "stabilizer.safetensors");
  const checkpoint::StateDict sd = checkpoint::loadStateDict(dir / "stabilizer.safetensors");
  checkpoint::CheckpointWeights strict(sd, true, "bidastabilizer");
  const net::BiDAStabilizer loaded(rt, checkpoint::ParamScope(strict));
  CHECK(strict.finish().ok());

  // The loaded weights are the ones the goldens were computed with (downsample.1's values
  // for each bn3): the temporal part gives the golden output.
  const auto disp = test::golden("bidastabilizer", "input_disp.npy"), output = test::golden("bidastabilizer", "output.npy");
  const auto fwd = test::golden("bidastabilizer", "flow_forward.npy"), bwd = test::golden("bidastabilizer", "flow_backward.npy");
  if (!disp.data.empty() && !output.data.empty() && !fwd.data.empty() && !bwd.data.empty()) {
    auto& q = rt.queue(0);
    const net::BiDAStabilizer::Flows flows{frames(q, fwd, 2), frames(q, bwd, 2)};
    test::checkParity("output (loaded checkpoint)", toHost(q, loaded.stabilize(q, frames(q, disp, 1), flows)), output);
  }

  checkpoint::StateDict other = detweights::synthesize(net::declaredParams(*net::ModelRegistry::builtin().find("searaft"), rt).specs);
  other.file = "searaft.pth";
  checkpoint::CheckpointWeights refused(other, true, "bidastabilizer");
  const net::BiDAStabilizer wrong(rt, checkpoint::ParamScope(refused));
  CHECK_THROWS_WITH_AS(refused.finish(), doctest::Contains("searaft.pth: does not fit bidastabilizer"),
                       checkpoint::CheckpointError);
}

TEST_CASE("end to end: the outputs are as close to the release's as rounding-level input changes move them") {
  const EndToEnd& e = kEndToEnd[0];
  const auto& [ours, golden] = endToEnd(e);
  if (golden.data.empty()) return;
  const Case c = goldenCase(e.folder);
  // The last bit of half the pixels flipped up or down, in a fixed pseudo-random pattern.
  ref::HostTensor video = c.video;
  uint32_t state = 12345;
  for (float& x : video.data) {
    state = state * 1664525u + 1013904223u;
    if (state >> 31) x = std::nextafter(x, (state & 0x40000000u) ? 1e9f : -1e9f);
  }
  auto& q = test::runtime().queue(0);
  const ref::HostTensor perturbed = toHost(q, stabilizer().forward(q, frames(q, video, 3), frames(q, c.disp, 1)));
  const double spread = test::checkParity("output from the perturbed input vs ours (spread)", perturbed,
                                          ref::HostTensor(golden.shape, ours.data), 1e-3);
  const double error = test::checkParity("ours vs the release", ours, golden, 1e-3);
  CHECK_MESSAGE(spread > 1e-4, "the input's rounding alone moves the output beyond the 1e-4 bar");
  CHECK_MESSAGE(error < 2 * spread, "we are no farther from the release than rounding-level input changes reach");
}
