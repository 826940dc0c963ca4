#pragma once
#include <optional>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"
#include "net/ops/conv_transpose.h"

namespace bidacl::net::igev {
using checkpoint::ParamScope;

// How one of IGEV's BasicConv blocks normalises
// (third_party/IGEV-Stereo/core/submodule.py): BasicConv's BatchNorm
// (eval, folded into the convolution; its `bn.*` keys exist even where it is switched
// off), BasicConv_IN's InstanceNorm (no keys), or nothing with the `bn.*` keys unused
// (cost_agg.conv1_up).
enum class BlockNorm { Batch, Instance, UnusedBatch };

struct BasicConvConfig {
  int in = 0, out = 0;
  int dims = 2;          // 2 or 3 (is_3d)
  bool deconv = false;   // ConvTranspose, kernel 4, stride 2, padding 1
  int kernel = 3, stride = 1;
  BlockNorm norm = BlockNorm::Batch;
  bool relu = true;      // LeakyReLU(0.01)
};

// IGEV's BasicConv / BasicConv_IN: conv (no bias) → norm → LeakyReLU(0.01), keys
// `conv.weight` and, for the batch kinds, `bn.{weight,bias,running_mean,running_var,
// num_batches_tracked}`. Zero padding k//2 (pad 1 for the transposed ones).
class BasicConv {
 public:
  BasicConv(ocl::Runtime& rt, const ParamScope& scope, const BasicConvConfig& config);

  ocl::Shape outputShape(const ocl::Shape& input) const;
  int outChannels() const { return config_.out; }
  // out may be a channel view (a concatenation written in place).
  void forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const;
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  ops::Act act() const;
  BasicConvConfig config_;
  std::optional<ops::Conv2d> conv2d_;
  std::optional<ops::Conv3d> conv3d_;
  std::optional<ops::ConvTranspose2x> deconv_;
};

}  // namespace bidacl::net::igev
