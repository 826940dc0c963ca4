#pragma once

#include "net/igev/conv2x.h"
#include "net/igev/mobilenet_v2.h"
#include "net/taps.h"

namespace bidacl::net::igev {

// IGEV's feature maps of one image (third_party/IGEV-Stereo/core/extractor.py, Feature): [x4 48 @1/4, x8 64 @1/8,
// x16 192 @1/16, x32 160 @1/32].
struct FeatureMaps {
  ocl::Tensor x4, x8, x16, x32;
};

// `feature.`, class Feature: timm's MobileNetV2-1.0 stem and first six stages (grouped
// as block0 … block4, mobilenet_v2.h) and the up-sampling path deconv32_16, deconv16_8,
// deconv8_4 (Conv2x_IN) and conv4 (BasicConv_IN).
class Feature {
 public:
  Feature(ocl::Runtime& rt, const ParamScope& scope);
  // image (1,3,H,W) normalised to −1..1, H and W divisible by 32. Taps: the backbone's
  // outputs mnv2_stem (conv_stem + bn1 + act1, 32 @ 1/2), mnv2_block0 … mnv2_block4.
  FeatureMaps forward(ocl::Queue& q, const ocl::Tensor& image, Tap tap = {}) const;

 private:
  ops::Conv2d convStem_;
  MobileNetStage block0_, block1_, block2_, block3a_, block3b_, block4_;
  Conv2x deconv32_16_, deconv16_8_, deconv8_4_;
  BasicConv conv4_;
};

}  // namespace bidacl::net::igev
