#pragma once
#include <optional>
#include <vector>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net::igev {
using checkpoint::ParamScope;

// The blocks of timm's mobilenetv2_100 (timm 0.5.4,
// timm/models/efficientnet_blocks.py and efficientnet_builder.py): every conv without
// bias and followed by its own eval BatchNorm (folded in), ReLU6 activations.

// timm's DepthwiseSeparableConv: conv_dw 3×3 depthwise + bn1 + ReLU6, conv_pw 1×1 + bn2
// (no activation); residual only at stride 1 with in == out.
class DepthwiseSeparable {
 public:
  DepthwiseSeparable(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  bool residual_;
  ops::Conv2d convDw_, convPw_;
};

// timm's InvertedResidual: conv_pw 1×1 in→mid + bn1 + ReLU6, conv_dw 3×3 depthwise with the
// stride + bn2 + ReLU6, conv_pwl 1×1 mid→out + bn3 (linear), + x at stride 1 with in == out.
class InvertedResidual {
 public:
  InvertedResidual(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, int expansion);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  bool residual_;
  ops::Conv2d convPw_, convDw_, convPwl_;
};

// One timm stage: `count` blocks (keys `<i>`), the first with the stride and the width
// change. Stage 0 is the single DS block, the others inverted residuals of expansion 6.
class MobileNetStage {
 public:
  MobileNetStage(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, int count,
                 bool depthwiseSeparable);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  std::optional<DepthwiseSeparable> ds_;
  std::vector<InvertedResidual> blocks_;
};

}  // namespace bidacl::net::igev
