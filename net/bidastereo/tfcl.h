#pragma once
#include "cl/runtime.h"
#include "net/bidastereo/frame_features.h"
#include "net/ops/correlation.h"

namespace bidacl::net {

// BiDAStereo's triple-frame correlation (models/core/corr.py, TFCL;
// docs/release-conventions.md#bidastereo-context-and-tfcl). For frame t the left features are
// correlated with three right maps: R[t], Rfwd[t] = A(R[t−1], flow_forward[t−1]) and
// Rbwd[t] = A(R[t+1], flow_backward[t]) (R[t] itself at the ends), aligned at 1/4 and
// average-pooled to the scale, each sampled at (x + disp_x, y) and correlated over a 1×9
// (even iterations) or 3×3 (odd) window: 27 channels in the order (R, Rfwd, Rbwd).
// Nothing is stored per pair of pixels; the aligned maps are made again for each chunk
// of frames at each iteration (a warp, against the update block's convolutions), so
// only the left and right features are kept for the whole window.
class TFCL {
 public:
  // left, right: T frames of (256,h4,w4) features at 1/4; flows (T−1,2,h4,w4) at 1/4
  // (empty when T = 1).
  TFCL(FrameFeatures left, FrameFeatures right, const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward);

  // Selects the scale 1/(4·factor), factor 1, 2 or 4: pools the left and right features.
  void setScale(ocl::Queue& q, int factor);
  // out (n,27,h,w) for frames [t0, t0+n); disp (n,1|2,h,w) of those frames.
  void forward(ocl::Queue& q, const ocl::Tensor& disp, int t0, const ocl::Tensor& out, ops::CorrWindow window) const;

 private:
  // The right features aligned from a neighbour for frames [t0, t0+n), at the scale.
  ocl::Tensor aligned(ocl::Queue& q, int t0, int n, bool fromPrevious) const;
  ocl::Tensor pooled(ocl::Queue& q, const ocl::Tensor& x) const;
  // All frames pooled to the scale (the features themselves at 1/4).
  FrameFeatures pooled(ocl::Queue& q, const FrameFeatures& x) const;
  FrameFeatures left4_, right4_;
  ocl::Tensor forward4_, backward4_;
  FrameFeatures left_, right_;  // at the scale
  int factor_ = 1;
};

}  // namespace bidacl::net
