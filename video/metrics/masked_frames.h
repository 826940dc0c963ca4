#pragma once
#include <cstdint>

#include "net/reference/host_tensor.h"

namespace bidacl::metrics {

// The per-frame maps the release's metrics work on, formed exactly as its evaluation
// does (docs/release-conventions.md#masking): the prediction p is first multiplied by round(M); then, with
// b = [M > 0.5],  x = p·b,  y = |g|·b with NaN in y set to 0. Depth metrics convert
// both first: D = f·B / max(d, 1e-10). Everything is float32 arithmetic, as in the release.
// The inputs are T,1,H,W host tensors and are referenced, not copied.
class MaskedFrames {
 public:
  // Throws std::invalid_argument naming `what` unless the three are T,1,H,W alike.
  MaskedFrames(const ref::HostTensor& prediction, const ref::HostTensor& groundTruth,
               const ref::HostTensor& valid, const char* what);

  int frames() const { return frames_; }
  int height() const { return height_; }
  int width() const { return width_; }
  int64_t pixels() const { return int64_t(height_) * width_; }
  // The raw validity M of frame t (the release multiplies products of it, unthresholded).
  const float* valid(int t) const;

  // Masked disparities of frame t into x and y (pixels() floats each).
  void disparity(int t, float* x, float* y) const;
  // Masked depths of frame t. The release zeroes NaN of the predicted depth only in TCC.
  void depth(int t, float scaleFB, bool zeroNanPrediction, float* x, float* y) const;

 private:
  const float* plane(const ref::HostTensor& h, int t) const;

  const ref::HostTensor& prediction_;
  const ref::HostTensor& groundTruth_;
  const ref::HostTensor& valid_;
  int frames_ = 0, height_ = 0, width_ = 0;
};

}  // namespace bidacl::metrics
