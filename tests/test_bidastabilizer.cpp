// BiDAStabilizer against golden/bidastabilizer, stabilizer_batch and stabilizer_windows
// (the release with the deterministic weights of WEIGHTS.md, its SEA-RAFT normalising with
// each call's batch statistics), and loading checkpoints strictly.
#include <doctest/doctest.h>

#include <filesystem>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "net/windows.h"
#include "net/ops/elementwise.h"
#include "tests/golden.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

// A golden tensor on the device with the given shape (the goldens add unit batch dims).
ocl::Tensor device(ocl::Queue& q, const ref::HostTensor& h, ocl::Shape shape) {
  ocl::Tensor t(test::runtime(), std::move(shape));
  REQUIRE(t.count() == h.count());
  t.upload(q, h.data);
  return t;
}

ref::HostTensor host(ocl::Queue& q, const ocl::Tensor& t) { return {t.shape(), t.download(q)}; }

// Frames (T,C,H,W) of a golden (…,T,C,H,W).
ocl::Tensor frames(ocl::Queue& q, const ref::HostTensor& h, int64_t channels) {
  const int64_t H = h.dim(-2), W = h.dim(-1);
  return device(q, h, {h.count() / (channels * H * W), channels, H, W});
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

}  // namespace

TEST_CASE("the temporal part on the release's flows reproduces every golden stage") {
  const auto disp = test::golden("bidastabilizer", "input_disp.npy");
  const auto fwd = test::golden("bidastabilizer", "flow_forward.npy"), bwd = test::golden("bidastabilizer", "flow_backward.npy");
  const auto output = test::golden("bidastabilizer", "output.npy");
  if (disp.data.empty() || fwd.data.empty() || bwd.data.empty() || output.data.empty()) return;
  auto& q = test::runtime().queue(0);
  const net::BiDAStabilizer::Flows flows{frames(q, fwd, 2), frames(q, bwd, 2)};
  net::StabilizerTrace trace;
  const ocl::Tensor out = stabilizer().stabilize(q, frames(q, disp, 1), flows, &trace);
  test::checkParity("output", host(q, out), output);
  for (const auto& [file, ours] : {std::pair{"feat_extract_input.npy", trace.featExtractInput},
                                   {"feat_extract_output_c8.npy", trace.features.channels(0, 8)},
                                   {"backward_states_c8.npy", trace.backwardStates.channels(0, 8)},
                                   {"forward_states_c8.npy", trace.forwardStates.channels(0, 8)}}) {
    const auto golden = test::golden("bidastabilizer", file);
    if (!golden.data.empty()) test::checkParity(file, host(q, ours), golden);
  }
}

TEST_CASE("flows: SEA-RAFT-S with batch statistics between neighbouring frames, both directions") {
  const auto video = test::golden("bidastabilizer", "input_video.npy");
  const auto fwd = test::golden("bidastabilizer", "flow_forward.npy"), bwd = test::golden("bidastabilizer", "flow_backward.npy");
  if (video.data.empty() || fwd.data.empty() || bwd.data.empty()) return;
  auto& q = test::runtime().queue(0);
  const net::BiDAStabilizer::Flows flows = stabilizer().flows(q, frames(q, video, 3));
  test::checkParity("flow_forward", host(q, flows.forward), fwd);
  test::checkParity("flow_backward", host(q, flows.backward), bwd);

  // The correlation path 720p frames take gives the same flows.
  detweights::DeterministicWeights weights;
  const net::SeaRaft raft(test::runtime(), checkpoint::ParamScope(weights).sub("raft.model"),
                          net::NormKind::BatchStatistics, net::CorrPath::Features);
  const ocl::Tensor v = frames(q, video, 3);
  const ocl::Tensor pair = raft.normalizedPair(q, v.items(0, 1), v.items(1, 1));
  ocl::Tensor flow(test::runtime(), {1, 2, v.dim(2), v.dim(3)});
  raft.flow(q, pair, raft.features(q, pair.channels(0, 3)), raft.features(q, pair.channels(3, 3)), 4, flow);
  const int64_t n = flow.count();
  test::checkParity("flow_backward[0] (features path)", host(q, flow),
                    ref::HostTensor(flow.shape(), std::vector<float>(bwd.data.begin(), bwd.data.begin() + n)));
}

TEST_CASE("forward: one window from video and disparities to the golden output") {
  const Case c = goldenCase("bidastabilizer");
  if (!c.ok()) return;
  auto& q = test::runtime().queue(0);
  test::checkParity("output", host(q, stabilizer().forward(q, frames(q, c.video, 3), frames(q, c.disp, 1))), c.output);
}

TEST_CASE("forwardBatch pads sizes that are not multiples of 32 and crops back (golden/stabilizer_batch)") {
  const Case c = goldenCase("stabilizer_batch");
  if (!c.ok()) return;
  auto& q = test::runtime().queue(0);
  const ocl::Tensor out = stabilizer().forwardBatch(q, frames(q, c.video, 3), frames(q, c.disp, 1), 50);
  CHECK(out.shape() == ocl::Shape{4, 1, 136, 264});
  test::checkParity("output", host(q, out), c.output);
}

TEST_CASE("forwardBatch over several windows keeps the release's frames, T frames out (golden/stabilizer_windows)") {
  const Case c = goldenCase("stabilizer_windows");
  if (!c.ok()) return;
  auto& q = test::runtime().queue(0);
  const ocl::Tensor out = stabilizer().forwardBatch(q, frames(q, c.video, 3), frames(q, c.disp, 1), 4);
  CHECK(out.dim(0) == 9);
  test::checkParity("output", host(q, out), c.output);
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
    test::checkParity("output (loaded checkpoint)", host(q, loaded.stabilize(q, frames(q, disp, 1), flows)), output);
  }

  checkpoint::StateDict other = detweights::synthesize(net::declaredParams(*net::ModelRegistry::builtin().find("searaft"), rt).specs);
  other.file = "searaft.pth";
  checkpoint::CheckpointWeights refused(other, true, "bidastabilizer");
  const net::BiDAStabilizer wrong(rt, checkpoint::ParamScope(refused));
  CHECK_THROWS_WITH_AS(refused.finish(), doctest::Contains("searaft.pth: does not fit bidastabilizer"),
                       checkpoint::CheckpointError);
}
