// BiDAStereo (net/bidastereo) against the release's golden tensors, deterministic weights.
#include <doctest/doctest.h>

#include "net/bidastereo/cascade.h"
#include "net/detweights.h"
#include "net/ops/copy.h"
#include "net/ops/resize.h"
#include "tests/golden.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

const char* const kFolder = "bidastereo";

ocl::Tensor toDevice(ocl::Queue& q, const ref::HostTensor& t, ocl::Shape shape) {
  ocl::Tensor d(test::runtime(), std::move(shape));
  REQUIRE(d.count() == t.count());
  d.upload(q, t.data);
  return d;
}

ref::HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t) { return {t.shape(), t.download(q)}; }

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
      ops::fill(q, s.mhs[s.current].channels(c, 1), block.encoder().initialHiddenState()[c]);
  } else {
    s.mhs[s.current].upload(q, test::golden(kFolder, p + "mhs.npy").data);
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

}  // namespace

TEST_CASE("update_block reproduces its first call at 1/16 (all frames in one pass)") { checkUpdateCall("s16", 4); }
TEST_CASE("update_block reproduces its first call at 1/16 (encoder in chunks of 3 frames)") {
  checkUpdateCall("s16", 3);
}
TEST_CASE("update_block reproduces its first call at 1/8") { checkUpdateCall("s8", 2); }
