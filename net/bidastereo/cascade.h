#pragma once

#include "net/bidastereo/frame_features.h"
#include "net/bidastereo/update_block.h"
#include "net/taps.h"

namespace bidacl::net {

// BiDAStereo's coarse-to-fine refinement (models/core/bidastereo.py, BiDAStereo.forward) on one window,
// from the features and flows at 1/4: iters/2 iterations at 1/16, iters/2 at 1/8, iters at 1/4, the
// disparity and M carried across scales, net and inp restarting from the pooled context. The per-frame
// work (TFCL, the motion encoder, the masks) runs up to `frameChunk` frames at a time (fewer for large
// frames, frame_chunk.h), so its temporaries do not grow with T.
class Cascade {
 public:
  Cascade(ocl::Runtime& rt, const ParamScope& scope, int frameChunk = 4);

  // left, right: T frames of (256,H/4,W/4) fnet features, H/4 and W/4 divisible by 8;
  // flows (T−1,2,H/4,W/4) in 1/4-resolution pixels (empty when T = 1). Returns (T,1,H,W),
  // the signed x disparity-flow (negative = disparity) after the last iteration.
  // Taps (golden/bidastereo): predictions, every iteration's (T,1,H,W) at full resolution,
  // 1/16 first; the first update_block call of each scale as update_s16_*, update_s8_*,
  // update_s4_*, per frame (T,C,h,w): its inputs net, inp, corr, flow, mhs and outputs
  // out_net, out_mask, out_delta, out_mhs.
  ocl::Tensor forward(ocl::Queue& q, const FrameFeatures& left, const FrameFeatures& right,
                      const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward, int iters,
                      Tap tap = {}) const;

  const UpdateBlock& updateBlock() const { return update_; }

 private:
  void initContext(ocl::Queue& q, ScaleState& s, const FrameFeatures& left, int factor) const;
  // The ×4 convex upsampling of disp.x with the current masks: (T,1,4h,4w).
  ocl::Tensor upsampled(ocl::Queue& q, const ScaleState& s) const;
  UpdateBlock update_;
  int chunk_;
};

}  // namespace bidacl::net
