#include "net/searaft/sea_raft.h"

#include <optional>
#include <stdexcept>
#include <string>

#include "net/conv_params.h"
#include "net/ops/convex_upsample.h"
#include "net/ops/correlation.h"
#include "net/ops/elementwise.h"
#include "net/ops/pad.h"

namespace bidacl::net {
namespace {

constexpr int kDim = BasicUpdateBlock::kHidden;  // net and context: 128 channels each
constexpr int kCorrLevels = 4, kCorrChannels = 81 * kCorrLevels;

void requireImage(const ocl::Tensor& t, const char* what, int divisor) {
  if (t.rank() != 4 || t.dim(0) != 1 || t.dim(1) != 3)
    throw std::invalid_argument(std::string("SeaRaft: ") + what + " must be (1,3,H,W), got " +
                                ocl::shapeString(t.shape()));
  if (t.dim(2) < SeaRaft::kMinSize || t.dim(3) < SeaRaft::kMinSize)
    throw std::invalid_argument(std::string("SeaRaft: ") + what + " " + ocl::shapeString(t.shape()) +
                                " is below the 64×64 its 4-level correlation pyramid needs");
  if (t.dim(2) % divisor || t.dim(3) % divisor)
    throw std::invalid_argument(std::string("SeaRaft: ") + what + " " + ocl::shapeString(t.shape()) +
                                " must be divisible by " + std::to_string(divisor));
}

}  // namespace

SeaRaft::SeaRaft(ocl::Runtime& rt, const ParamScope& scope, NormKind norm, CorrPath corr)
    : norm_(norm),
      corr_(corr),
      cnet_(rt, scope.sub("cnet"), 6, norm),
      initConv_(loadConv2d(rt, scope.sub("init_conv"), 256, 2 * kDim, 3)),
      upsampleWeight_(rt, scope.sub("upsample_weight"), kDim, 256, 64 * 9, 1, 0.25f),
      flowHead_(rt, scope.sub("flow_head"), kDim, 256, 6, 3),
      fnet_(rt, scope.sub("fnet"), 3, norm),
      updateBlock_(rt, scope.sub("update_block")) {}

bool SeaRaft::useVolume(int64_t h8, int64_t w8) const {
  return corr_ == CorrPath::Volume || (corr_ == CorrPath::Auto && h8 * w8 <= 2048);
}

ocl::Tensor SeaRaft::normalizedPair(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2) const {
  requireImage(image1, "image1", 8);
  requireImage(image2, "image2", 8);
  if (image1.shape() != image2.shape())
    throw std::invalid_argument("SeaRaft: images of different shapes " + ocl::shapeString(image1.shape()) +
                                " and " + ocl::shapeString(image2.shape()));
  ocl::Tensor pair(image1.runtime(), {1, 6, image1.dim(2), image1.dim(3)});
  ops::affine(q, image1, pair.channels(0, 3), 2.f / 255.f, -1.f);
  ops::affine(q, image2, pair.channels(3, 3), 2.f / 255.f, -1.f);
  return pair;
}

ocl::Tensor SeaRaft::features(ocl::Queue& q, const ocl::Tensor& images) const { return fnet_.forward(q, images); }

void SeaRaft::upsample(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& flow8, const ocl::Tensor* info8,
                       const ocl::Tensor& flowOut, const ocl::Tensor* infoOut) const {
  ocl::Tensor mask(net.runtime(), {1, upsampleWeight_.outChannels(), net.dim(2), net.dim(3)});
  upsampleWeight_.forward(q, net, mask);
  ops::convexUpsample(q, flow8, mask, flowOut, 8, 8.f);
  if (infoOut) ops::convexUpsample(q, *info8, mask, *infoOut, 8, 1.f);
}

void SeaRaft::flow(ocl::Queue& q, const ocl::Tensor& pair, const ocl::Tensor& fmap1, const ocl::Tensor& fmap2,
                   int iters, const ocl::Tensor& out, Tap tap) const {
  if (iters < 0) throw std::invalid_argument("SeaRaft: iters must be ≥ 0, got " + std::to_string(iters));
  if (pair.rank() != 4 || pair.dim(0) != 1 || pair.dim(1) != 6 || pair.dim(2) % 8 || pair.dim(3) % 8)
    throw std::invalid_argument("SeaRaft: the normalised pair must be (1,6,H,W) with H, W divisible by 8, got " +
                                ocl::shapeString(pair.shape()));
  ocl::Runtime& rt = pair.runtime();
  const int64_t H = pair.dim(2), W = pair.dim(3), h = H / 8, w = W / 8;
  const ocl::Shape fmapShape{1, 256, h, w};
  if (fmap1.shape() != fmapShape || fmap2.shape() != fmapShape || out.shape() != ocl::Shape{1, 2, H, W})
    throw std::invalid_argument("SeaRaft: features " + ocl::shapeString(fmap1.shape()) + ", " +
                                ocl::shapeString(fmap2.shape()) + " and output " + ocl::shapeString(out.shape()) +
                                " do not fit the pair " + ocl::shapeString(pair.shape()));
  // [net | context | motion]: the update block reads its concat in place.
  ocl::Tensor state(rt, {1, 3 * kDim, h, w});
  initConv_.forward(q, cnet_.forward(q, pair), state.channels(0, 2 * kDim));
  const ocl::Tensor net = state.channels(0, kDim);

  ocl::Tensor head(rt, {1, 6, h, w}), flow8(rt, {1, 2, h, w});
  flowHead_.forward(q, net, head);
  ops::copy(q, head.channels(0, 2), flow8);
  const ocl::Tensor info8 = head.channels(2, 4);
  const auto upsampledFlow = [&] {
    ocl::Tensor up(rt, {1, 2, H, W});
    upsample(q, net, flow8, nullptr, up, nullptr);
    return up;
  };
  tap("flow_all", upsampledFlow);

  std::optional<ops::CorrPyramid> volume;
  std::optional<ops::CorrFeatures> windows;
  if (iters > 0) {
    if (useVolume(h, w)) volume = ops::allPairsPyramid(q, fmap1, fmap2, kCorrLevels);
    else windows = ops::corrFeatures(q, fmap1, fmap2, kCorrLevels);
  }
  ocl::Tensor corr(rt, {1, kCorrChannels, h, w});
  for (int it = 0; it < iters; ++it) {
    if (volume) ops::corrLookup(q, *volume, flow8, corr);
    else ops::corrLookup(q, *windows, flow8, corr);
    updateBlock_.forward(q, state, corr, flow8);
    flowHead_.forward(q, net, head);
    ops::axpby(q, flow8, head.channels(0, 2), flow8);  // info8 (channels 2–5) is replaced, not accumulated
    tap("flow_all", upsampledFlow);
  }
  tap("info", [&] {
    ocl::Tensor up(rt, {1, 4, H, W});
    upsample(q, net, flow8, &info8, ocl::Tensor(rt, {1, 2, H, W}), &up);
    return up;
  });
  upsample(q, net, flow8, nullptr, out, nullptr);
}

ocl::Tensor SeaRaft::forward(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2, int iters,
                             Tap tap) const {
  requireImage(image1, "image1", 1);
  requireImage(image2, "image2", 1);
  ocl::Runtime& rt = image1.runtime();
  const ops::Padding pad = ops::inputPadderPadding(image1.dim(2), image1.dim(3), 8);
  auto padded = [&](const ocl::Tensor& x) {
    if (pad.none()) return x;
    ocl::Tensor p(rt, ops::paddedShape(x.shape(), pad));
    ops::pad(q, x, p, pad);
    return p;
  };
  const ocl::Tensor pair = normalizedPair(q, padded(image1), padded(image2));
  const int64_t H = pair.dim(2), W = pair.dim(3);
  ocl::Tensor fmap1, fmap2;
  if (norm_ == NormKind::BatchStatistics) {
    fmap1 = features(q, pair.channels(0, 3));
    fmap2 = features(q, pair.channels(3, 3));
  } else {  // per-item norms: both images in one batch
    const ocl::Tensor both = features(q, pair.reshaped({2, 3, H, W}));
    fmap1 = both.items(0, 1);
    fmap2 = both.items(1, 1);
  }
  ocl::Tensor flow(rt, {1, 2, H, W});
  this->flow(q, pair, fmap1, fmap2, iters, flow, tap);
  if (pad.none()) return flow;
  ocl::Tensor cropped(rt, {1, 2, image1.dim(2), image1.dim(3)});
  ops::unpad(q, flow, cropped, pad);
  return cropped;
}

}  // namespace bidacl::net
