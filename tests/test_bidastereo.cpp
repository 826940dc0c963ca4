// BiDAStereo (net/bidastereo) against the release's golden tensors, deterministic weights.
#include <doctest/doctest.h>

#include "net/bidastereo/bida_stereo.h"
#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/safetensors.h"
#include "net/model_registry.h"
#include "net/detweights.h"
#include "net/ops/copy.h"
#include "net/ops/resize.h"
#include "tests/golden.h"
#include "tests/network_checks.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

const char* const kFolder = "bidastereo";

using test::toDevice;
using test::toHost;

ocl::Tensor perFrame(ocl::Queue& q, const ocl::Tensor& bcthw) {
  const ocl::Shape& s = bcthw.shape();
  ocl::Tensor out(test::runtime(), {s[2], s[1], s[3], s[4]});
  ops::transposeNC(q, bcthw.reshaped({s[1], s[2], s[3], s[4]}), out);
  return out;
}

// The golden flows at 1/4, (T−1,2,h4,w4), resized to h×w as the release does (×h/h4).
ocl::Tensor flowsAt(ocl::Queue& q, const std::string& file, int h, int w) {
  const ref::HostTensor g = test::golden(kFolder, file);
  const ocl::Tensor f4 = toDevice(q, g, {g.dim(1), g.dim(2), g.dim(3), g.dim(4)});
  if (f4.dim(2) == h) return f4;
  ocl::Tensor out(test::runtime(), {f4.dim(0), 2, h, w});
  ops::resizeBilinear(q, f4, out, true, static_cast<float>(h) / f4.dim(2));
  return out;
}

struct Weights {
  detweights::DeterministicWeights source;
  checkpoint::ParamScope root{source};
};

// One update_block call from the golden inputs of its first call at a scale ("s16", "s8"),
// its outputs compared with the golden ones; chunk = frames per encoder pass.
void checkUpdateCall(const std::string& scale, int chunk) {
  auto& rt = test::runtime();
  auto& q = rt.queue();
  const std::string p = "update_" + scale + "_";
  const ref::HostTensor net = test::golden(kFolder, p + "net.npy");
  if (net.data.empty()) return;
  const int frames = static_cast<int>(net.dim(0)), h = static_cast<int>(net.dim(2)), w = static_cast<int>(net.dim(3));
  Weights weights;
  const net::UpdateBlock block(rt, weights.root.sub("update_block"));

  net::ScaleState s(rt, frames, h, w);
  ops::transposeNC(q, toDevice(q, net, net.shape), net::frameRange(s.net(), 0, frames));
  const ref::HostTensor inp = test::golden(kFolder, p + "inp.npy");
  ops::transposeNC(q, toDevice(q, inp, inp.shape), net::frameRange(s.inp(), 0, frames));
  s.disp.upload(q, test::golden(kFolder, p + "flow.npy").data);
  if (scale == "s16") {
    for (int c = 0; c < net::kHiddenState; ++c)
      ops::fill(q, s.mhs.channels(c, 1), block.encoder().initialHiddenState()[c]);
  } else {
    s.mhs.upload(q, test::golden(kFolder, p + "mhs.npy").data);
  }
  s.flowsForward = flowsAt(q, "flows_forward.npy", h, w);
  s.flowsBackward = flowsAt(q, "flows_backward.npy", h, w);
  const ref::HostTensor corr = test::golden(kFolder, p + "corr.npy");
  const ocl::Tensor corrDevice = toDevice(q, corr, corr.shape);
  for (int t0 = 0; t0 < frames; t0 += chunk) {
    const int n = std::min(chunk, frames - t0);
    ocl::Tensor c(rt, {n, net::kCorr, h, w});
    ops::copy(q, corrDevice.items(t0, n), c);
    block.motion(q, s, c, t0);
  }
  block.update(q, s);
  test::checkParity(p + "out_net", toHost(q, perFrame(q, s.net())), test::golden(kFolder, p + "out_net.npy"));
  test::checkParity(p + "out_delta", toHost(q, perFrame(q, s.delta)), test::golden(kFolder, p + "out_delta.npy"));
  test::checkParity(p + "out_mhs", toHost(q, s.hiddenState()), test::golden(kFolder, p + "out_mhs.npy"));
  test::checkParity(p + "out_mask", toHost(q, block.mask(q, s, 0, frames)), test::golden(kFolder, p + "out_mask.npy"));
}

// Channels [0, c) of a per-frame (T,C,h,w) host tensor (the golden keeps 32 of 128 at 1/4).
ref::HostTensor firstChannels(const ref::HostTensor& t, int64_t c) {
  const int64_t frames = t.dim(0), plane = t.dim(2) * t.dim(3);
  ref::HostTensor r({frames, c, t.dim(2), t.dim(3)});
  for (int64_t f = 0; f < frames; ++f)
    std::copy_n(&t.data[f * t.dim(1) * plane], c * plane, &r.data[f * c * plane]);
  return r;
}

// A golden video, (1,T,3,H,W) or (T,3,H,W), as (T,3,H,W) on the device.
ocl::Tensor video(ocl::Queue& q, const std::string& folder, const std::string& file) {
  const ref::HostTensor g = test::golden(folder, file);
  const int o = static_cast<int>(g.shape.size()) - 4;
  return toDevice(q, g, {g.dim(o), g.dim(o + 1), g.dim(o + 2), g.dim(o + 3)});
}
ocl::Tensor video(ocl::Queue& q, const std::string& file) { return video(q, kFolder, file); }

// One BiDAStereo with the deterministic weights for every end-to-end case (building it
// uploads 12M parameters).
const net::BiDAStereo& network() {
  static Weights weights;
  static const net::BiDAStereo model(test::runtime(), weights.root, 3);
  return model;
}

}  // namespace

TEST_CASE("update_block reproduces its first call at 1/16 (all frames in one pass)") { checkUpdateCall("s16", 4); }
TEST_CASE("update_block reproduces its first call at 1/16 (encoder in chunks of 3 frames)") {
  checkUpdateCall("s16", 3);
}
TEST_CASE("update_block reproduces its first call at 1/8") { checkUpdateCall("s8", 2); }

TEST_CASE("fnet and the cascade from the golden flows reproduce every intermediate, the predictions and the output") {
  auto& rt = test::runtime();
  auto& q = rt.queue();
  if (test::golden(kFolder, "fnet_left_f0.npy").data.empty()) return;
  Weights weights;
  const net::Fnet fnet(rt, weights.root.sub("fnet"), 3);
  const ocl::Tensor left = fnet.forward(q, video(q, "input_left.npy"));
  const ocl::Tensor right = fnet.forward(q, video(q, "input_right.npy"));
  test::checkParity("fnet_left_f0", toHost(q, left.items(0, 1)), test::golden(kFolder, "fnet_left_f0.npy"));
  test::checkParity("fnet_right_f3", toHost(q, right.items(3, 1)), test::golden(kFolder, "fnet_right_f3.npy"));

  const int h4 = static_cast<int>(left.dim(2)), w4 = static_cast<int>(left.dim(3));
  // Chunks of 3 frames: one full and one short chunk, touching both ends of the window.
  const net::Cascade cascade(rt, weights.root, 3);
  net::Taps taps;
  const ocl::Tensor out = cascade.forward(q, left, right, flowsAt(q, "flows_forward.npy", h4, w4),
                                          flowsAt(q, "flows_backward.npy", h4, w4), 4, taps);
  for (const std::string scale : {"s16", "s8", "s4"}) {
    const std::string p = "update_" + scale + "_";
    const bool cut = scale == "s4";  // at 1/4 the golden keeps net and inp channels 0..31
    for (const char* hidden : {"net", "inp", "out_net"}) {
      const std::string file = p + hidden + (cut ? "_c32" : "");
      const ref::HostTensor ours = test::tapped(q, taps, p + hidden);
      test::checkParity(file, cut ? firstChannels(ours, 32) : ours, test::golden(kFolder, file + ".npy"));
    }
    for (const char* part : {"corr", "flow", "out_mask", "out_delta", "out_mhs"}) test::checkTap(q, taps, kFolder, p + part);
    if (scale != "s16") test::checkTap(q, taps, kFolder, p + "mhs");
  }
  test::checkTap(q, taps, kFolder, "predictions");
  test::checkParity("output", toHost(q, out), test::golden(kFolder, "output.npy"));
}

TEST_CASE("BiDAStereo end to end: its RAFT flows, fnet and the output of golden/bidastereo") {
  auto& q = test::runtime().queue();
  if (test::golden(kFolder, "output.npy").data.empty()) return;
  net::Taps taps({"flows_forward", "flows_backward", "fnet_left", "predictions"});
  const ocl::Tensor out = network().forward(q, video(q, "input_left.npy"), video(q, "input_right.npy"), 4, taps);
  test::checkTap(q, taps, kFolder, "flows_forward");
  test::checkTap(q, taps, kFolder, "flows_backward");
  test::checkParity("fnet_left_f0", toHost(q, taps.extract(q, "fnet_left").items(0, 1)),
                    test::golden(kFolder, "fnet_left_f0.npy"));
  test::checkTap(q, taps, kFolder, "predictions");
  CHECK(taps.names().size() == 4);
  test::checkParity("output", toHost(q, out), test::golden(kFolder, "output.npy"));
}

TEST_CASE("BiDAStereo forward_batch_test pads to /32 and crops back (golden/bidastereo_batch)") {
  auto& q = test::runtime().queue();
  const std::string folder = "bidastereo_batch";
  const ref::HostTensor golden = test::golden(folder, "output.npy");
  if (golden.data.empty()) return;
  const ocl::Tensor out = network().forwardBatchTest(q, video(q, folder, "input_left.npy"),
                                                     video(q, folder, "input_right.npy"), 4, 14);
  test::checkParity("bidastereo_batch output", toHost(q, out), golden);
}

TEST_CASE("BiDAStereo forward_batch_test over windows: appended last frame, short last window (golden/bidastereo_windows)") {
  auto& q = test::runtime().queue();
  const std::string folder = "bidastereo_windows";
  const ref::HostTensor golden = test::golden(folder, "output.npy");
  if (golden.data.empty()) return;
  const ocl::Tensor out = network().forwardBatchTest(q, video(q, folder, "input_left.npy"),
                                                     video(q, folder, "input_right.npy"), 4, 4);
  test::checkParity("bidastereo_windows output", toHost(q, out), golden);
}

TEST_CASE("a synthesized BiDAStereo checkpoint loads strictly; RAFT's is refused by name") {
  auto& rt = test::runtime();
  const net::ModelRegistry& registry = net::ModelRegistry::builtin();
  const net::NetworkParams params = net::declaredParams(*registry.find("bidastereo"), rt);
  CHECK(params.learnable() == 12161552);
  test::TempDir dir;
  checkpoint::writeSafetensors(detweights::synthesize(params.specs), dir / "bidastereo.safetensors");
  const checkpoint::StateDict sd = checkpoint::loadStateDict(dir / "bidastereo.safetensors");
  {
    checkpoint::CheckpointWeights weights(sd, true, "bidastereo");
    const net::BiDAStereo model(rt, checkpoint::ParamScope(weights));
    CHECK(weights.finish().ok());
  }
  // The file serves the recipe's values: one tensor of each part.
  checkpoint::CheckpointWeights served(sd, false, "bidastereo");
  for (const char* key : {"update_block.gru.convq3.weight", "raft.model.fnet.conv1.bias", "fnet.conv2.weight"}) {
    CAPTURE(key);
    const checkpoint::ParamSpec* spec = params.find(key);
    REQUIRE(spec);
    CHECK(served.fetch(*spec).data == detweights::values(key, spec->shape));
  }

  const net::NetworkParams raft = net::declaredParams(*registry.find("raft"), rt);
  checkpoint::writeSafetensors(detweights::synthesize(raft.specs), dir / "raft.safetensors");
  const checkpoint::StateDict other = checkpoint::loadStateDict(dir / "raft.safetensors");
  const std::string message = test::errorOf([&] {
    checkpoint::CheckpointWeights weights(other, true, "bidastereo");
    const net::BiDAStereo model(rt, checkpoint::ParamScope(weights));
    weights.finish();
  });
  CAPTURE(message);
  CHECK(message.find("bidastereo") != std::string::npos);
  CHECK(message.find("update_block.gru.convz1.0.weight") != std::string::npos);
  CHECK(message.find("raft.model.fnet.conv1.weight") != std::string::npos);
}
