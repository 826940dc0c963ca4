#pragma once
#include "net/ops/pad.h"
#include "net/raft/basic_update_block.h"
#include "net/raft_family/basic_encoder.h"
#include "net/taps.h"

namespace bidacl::net {

// How RAFT's correlation is stored: the all-pairs volume pyramid (cheap to look up, 4/3 of
// (h·w)² floats), or the features alone with the correlations computed at each lookup
// (linear memory; faster for large images at RAFT's iteration counts, net/ops/correlation.h).
enum class RaftCorrelation { Auto, Volume, Features };

// RAFT (large), BiDAStereo's flow network (third_party/RAFT/core/raft.py): `fnet` BasicEncoder (instance) on
// both images, `cnet` BasicEncoder (batch, eval) on image 1, all-pairs correlation of 4
// levels, radius 4, `update_block` iterated, ×8 convex upsampling.
class Raft {
 public:
  // The release divides by (size − 1) of its coarsest correlation level, which is 1 below
  // 128 pixels (NaN) or 0 below 64: smaller inputs are padded up to this (replicate).
  static constexpr int kMinimumSize = 128;

  Raft(ocl::Runtime& rt, const ParamScope& scope, RaftCorrelation correlation = RaftCorrelation::Auto);

  // image1/2 (1,3,H,W) RGB 0..255 → flow image1→image2 (1,2,H,W) in pixels. Taps
  // (golden/raft): fnet1, fnet2, cnet (before the tanh / ReLU split), flow_low.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& image1, const ocl::Tensor& image2, int iters = 20,
                      Tap tap = {}) const;

  // The padding forward applies: InputPadder to /8, and up to kMinimumSize.
  static ops::Padding padding(int64_t h, int64_t w);
  // Whether Auto stores the volume for 1/8 maps of h×w pixels.
  static bool volumeFits(int64_t h8, int64_t w8);

 private:
  BasicEncoder fnet_, cnet_;
  raft::BasicUpdateBlock updateBlock_;
  RaftCorrelation correlation_;
};

}  // namespace bidacl::net
