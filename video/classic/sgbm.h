#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::classic {

// Semi-global block matching (OpenCV StereoSGBM) as the weight-free per-frame method.
struct SgbmResult {
  ref::HostTensor disparity;  // (1, H, W) positive pixels; 0 where invalid
  ref::HostTensor valid;      // (1, H, W) 1 = matched, 0 = invalid (occluded, no texture, or a
                              // disparity that would put the point outside the right image)
};

struct SgbmParams {
  int maxDisparity = 0;  // 0: from the width (W/4, a multiple of 16, between 16 and 256)
  int blockSize = 5;
};

// left, right: (3, H, W) RGB 0..255 of one rectified pair.
SgbmResult sgbm(const ref::HostTensor& left, const ref::HostTensor& right, const SgbmParams& params = {});

// The disparity search range SGBM uses for an image of this width.
int sgbmDisparityRange(int width, const SgbmParams& params = {});

// Fills invalid pixels so a network downstream sees a dense map: along each row an
// invalid run takes the smaller (farther) of the valid disparities at its two ends —
// occlusions belong to the background — or the one end it has; a row with no valid
// pixel takes the nearest filled row above or below, and an image with none is 0.
ref::HostTensor fillInvalid(const ref::HostTensor& disparity, const ref::HostTensor& valid);

}  // namespace bidacl::classic
