#pragma once
#include "net/searaft/basic_update_block.h"
#include "net/searaft/conv_head.h"
#include "net/searaft/res_net_fpn.h"
#include "net/taps.h"

namespace bidacl::net {

// How SEA-RAFT's correlation pyramid is held (both give the release's numbers):
// Volume stores the all-pairs volume (4/3·(h·w)² floats at 1/8 resolution), Features
// computes each window from the features at lookup time; Auto picks the volume while
// it is small (h·w ≤ 2048 at 1/8, e.g. 256×512), where it is also faster for 4 lookups.
enum class CorrPath { Auto, Volume, Features };

// SEA-RAFT-S (third_party/SEA-RAFT/core/raft.py): `cnet` ResNetFPN on the image pair, `init_conv`, `flow_head`,
// `upsample_weight`, `fnet` ResNetFPN on each image, `update_block`, 4 iterations.
// NormKind::BatchEval is the standalone network (eval mode); NormKind::BatchStatistics
// is the copy inside BiDAStabilizer (normalised with each call's statistics,
// docs/release-conventions.md#normalisation).
class SeaRaft {
 public:
  static constexpr int kMinSize = 64;  // the 4th correlation level needs 1/64 ≥ 1 pixel
  SeaRaft(ocl::Runtime& rt, const ParamScope& scope, NormKind norm = NormKind::BatchEval,
          CorrPath corr = CorrPath::Auto);

  // image1, image2 (1,3,H,W) RGB 0..255 → flow image1→image2 (1,2,H,W); pads to /8
  // (InputPadder, replicate) and crops back. Refuses inputs below 64×64. Taps: those of
  // flow, at the padded size.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2, int iters = 4,
                      Tap tap = {}) const;

  // The same in pieces, for callers that reuse each image's features across pairs
  // (BiDAStabilizer). Sizes divisible by 8, at least 64.
  // concat(2·image1/255 − 1, 2·image2/255 − 1): (1,6,H,W), cnet's input.
  ocl::Tensor normalizedPair(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2) const;
  // fnet on normalised images (N,3,H,W) (e.g. a 3-channel view of a pair) → (N,256,H/8,W/8);
  // N = 1 with batch statistics.
  ocl::Tensor features(ocl::Queue& q, const ocl::Tensor& images) const;
  // The flow of a normalised pair with its images' features, written to out (1,2,H,W)
  // (a view is fine). Taps (golden/searaft), full size: flow_all, (iters+1,2,H,W) after the
  // init and after each iteration; info, (1,4,H,W) the last (mixture weights 2, log b 2).
  void flow(ocl::Queue& q, const ocl::Tensor& pair, const ocl::Tensor& fmap1, const ocl::Tensor& fmap2, int iters,
            const ocl::Tensor& out, Tap tap = {}) const;

 private:
  void upsample(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& flow8, const ocl::Tensor* info8,
                const ocl::Tensor& flowOut, const ocl::Tensor* infoOut) const;
  bool useVolume(int64_t h8, int64_t w8) const;

  NormKind norm_;
  CorrPath corr_;
  ResNetFPN cnet_;
  ops::Conv2d initConv_;
  ConvHead upsampleWeight_, flowHead_;
  ResNetFPN fnet_;
  BasicUpdateBlock updateBlock_;
};

}  // namespace bidacl::net
