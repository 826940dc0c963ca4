#pragma once
#include "net/bidastabilizer/residual_blocks_with_input_conv.h"
#include "net/searaft/sea_raft.h"
#include "net/taps.h"

namespace bidacl::net {

// BiDAStabilizer (models/core/bidastabilizer.py): SEA-RAFT-S flows between neighbouring frames (`raft.model.`,
// batch-statistics norm), then the temporal part: neighbour alignment of the disparities,
// `feat_extract`, the backward and forward recurrences (`backward_resblocks`,
// `forward_resblocks`) and the per-frame head (`fusion`, `conv_hr`, `conv_last`).
//
// Memory: the release keeps F and hb (48 channels per frame each) for the whole window.
// Here only hb is kept; F[i] is recomputed in the forward pass for i > 0 (up to a
// quarter more temporal compute, one full set of 48-channel maps less), every other map
// exists for one frame at a time, and hb[i] is released as soon as frame i's head has
// run.
class BiDAStabilizer {
 public:
  static constexpr int kFlowIters = 4;  // SEA-RAFT-S's configuration
  static constexpr int kPadDivisor = 32;
  BiDAStabilizer(ocl::Runtime& rt, const ParamScope& scope, CorrPath corr = CorrPath::Auto);

  struct Flows {
    ocl::Tensor forward, backward;  // (T-1,2,H,W) each, docs/release-conventions.md#flow-directions; empty for T = 1
  };
  // video (T,3,H,W) RGB 0..255, already padded (H, W divisible by 8, at least 64):
  // backward[i] = flow(i → i+1), forward[i] = flow(i+1 → i). Each frame's fnet runs once.
  Flows flows(ocl::Queue& q, const ocl::Tensor& video) const;
  // disp (T,1,H,W) NEGATIVE, padded like the flows → (T,1,H,W) NEGATIVE. Taps
  // (golden/bidastabilizer), in frame order: feat_extract_input (T,3,H,W) [Dprev, D, Dnext]
  // with D = −disp; feat_extract_output, F; backward_states, hb; forward_states, g (T,48,H,W).
  ocl::Tensor stabilize(ocl::Queue& q, const ocl::Tensor& disp, const Flows& flows, Tap tap = {}) const;
  // One window: pads video and disp to /32 (InputPadder, replicate), flows + stabilize,
  // crops back.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& video, const ocl::Tensor& disp) const;
  // The release's forward_batch: windows of kernelSize frames (net/windows.h
  // stabilizerWindows), each through forward; exactly T frames out, NEGATIVE.
  ocl::Tensor forwardBatch(ocl::Queue& q, const ocl::Tensor& video, const ocl::Tensor& disp,
                           int kernelSize = 50) const;

 private:
  static constexpr int kChannels = 48;
  // [Dprev[i], D[i], Dnext[i]] into x3 (1,3,H,W).
  void featureInput(ocl::Queue& q, const ocl::Tensor& disp, const Flows& flows, int64_t i,
                    const ocl::Tensor& x3) const;
  // out (1,1,H,W) = −(conv_last(LReLU(conv_hr(LReLU(fusion(concat(hb, g)))))) + D);
  // fused (1,48,H,W) is scratch for fusion's output.
  void head(ocl::Queue& q, const ocl::Tensor& hb, const ocl::Tensor& g, const ocl::Tensor& disp,
            const ocl::Tensor& fused, const ocl::Tensor& out) const;

  SeaRaft raft_;
  ResidualBlocksWithInputConv featExtract_, backwardResblocks_, forwardResblocks_;
  // `fusion` (1×1 on concat(hb, g)) split by input halves, so that hb and g are read where
  // they are instead of being copied into a concat: fusion(…) = backward(hb) + forward(g).
  struct FusionHalves {
    ops::Conv2d backward, forward;
  };
  static FusionHalves splitFusion(ocl::Runtime& rt, const ParamScope& scope, int channels);
  FusionHalves fusion_;
  ops::Conv2d convHr_;
  // `conv_last` with its sign flipped, so that adding the negative input disparity gives
  // the negative output directly: −(o + D) = (−conv_last)(…) + disp.
  ops::Conv2d convLastNegated_;
};

}  // namespace bidacl::net
