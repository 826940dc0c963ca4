#include "net/raft/raft.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "net/ops/convex_upsample.h"
#include "net/ops/correlation.h"
#include "net/ops/elementwise.h"
#include "net/raft_family/input_pair.h"

namespace bidacl::net {
namespace {

constexpr int kLevels = 4, kCorrChannels = 4 * 81;
// Above this many level-0 volume elements (256 MB) Auto computes correlations from the
// features: at 1/8 of 720p the volume would take 1.1 GB.
constexpr int64_t kVolumeLimit = int64_t(1) << 26;

BasicEncoderConfig encoder(NormKind norm) {
  BasicEncoderConfig c;
  c.norm = norm;
  c.stemStride = 2;
  c.layer3Stride = 2;
  c.outputDim = 256;
  return c;
}

// InputPadder's split (⌊pad/2⌋ before, the rest after) of growing n to `to`.
std::pair<int, int> split(int64_t n, int64_t to) {
  const int pad = static_cast<int>(to - n);
  return {pad / 2, pad - pad / 2};
}

}  // namespace

Raft::Raft(ocl::Runtime& rt, const ParamScope& scope, RaftCorrelation correlation)
    : fnet_(rt, scope.sub("fnet"), encoder(NormKind::Instance)),
      cnet_(rt, scope.sub("cnet"), encoder(NormKind::BatchEval)),
      updateBlock_(rt, scope.sub("update_block"), kCorrChannels),
      correlation_(correlation) {}

ops::Padding Raft::padding(int64_t h, int64_t w) {
  auto target = [](int64_t n) { return std::max<int64_t>((n + 7) / 8 * 8, kMinimumSize); };
  ops::Padding p;
  std::tie(p.top, p.bottom) = split(h, target(h));
  std::tie(p.left, p.right) = split(w, target(w));
  return p;
}

bool Raft::volumeFits(int64_t h8, int64_t w8) { return h8 * w8 * h8 * w8 <= kVolumeLimit; }

ocl::Tensor Raft::forward(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2, int iters,
                          Tap tap) const {
  const InputPair in = inputPair(q, "Raft", image1, image2, iters, padding);
  const ocl::Tensor& images = in.images;
  ocl::Runtime& rt = *q.runtime;

  // One image at a time (instance norm is per item, so the result is the release's
  // batched one): the full-resolution stem maps of only one image are alive at once.
  const ocl::Tensor f1 = fnet_.forward(q, images.items(0, 1)), f2 = fnet_.forward(q, images.items(1, 1));
  const ocl::Tensor cnet = cnet_.forward(q, images.items(0, 1));
  tap(q, "fnet1", f1);
  tap(q, "fnet2", f2);
  tap(q, "cnet", cnet);
  const int64_t h8 = cnet.dim(2), w8 = cnet.dim(3);
  using UB = raft::BasicUpdateBlock;
  ocl::Tensor h(rt, {1, UB::kHidden, h8, w8}), hx(rt, {1, UB::kInputChannels, h8, w8});
  ops::activation(q, cnet.channels(0, UB::kHidden), h, ops::Act::Tanh);
  ops::activation(q, cnet.channels(UB::kHidden, UB::kContext), hx.channels(UB::kHidden, UB::kContext),
                  ops::Act::ReLU);

  const bool volume = correlation_ == RaftCorrelation::Volume ||
                      (correlation_ == RaftCorrelation::Auto && volumeFits(h8, w8));
  ops::CorrPyramid pyramid;
  ops::CorrFeatures features;
  if (volume) pyramid = ops::allPairsPyramid(q, f1, f2, kLevels);
  else features = ops::corrFeatures(q, f1, f2, kLevels);

  ocl::Tensor flow(rt, {1, 2, h8, w8}), corr(rt, {1, kCorrChannels, h8, w8});
  ops::fill(q, flow, 0.f);
  for (int i = 0; i < iters; ++i) {
    if (volume) ops::corrLookup(q, pyramid, flow, corr);
    else ops::corrLookup(q, features, flow, corr);
    updateBlock_.forward(q, h, hx, corr, flow);
  }
  const ocl::Tensor mask = updateBlock_.upsampleMask(q, h);
  tap(q, "flow_low", flow);
  ocl::Tensor up(rt, {1, 2, images.dim(2), images.dim(3)});
  ops::convexUpsample(q, flow, mask, up, 8, 8.f);
  return in.cropped(q, up);
}

}  // namespace bidacl::net
