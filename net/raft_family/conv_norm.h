#pragma once
#include <string>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// How a RAFT-family encoder normalises after a convolution (docs/release-conventions.md#normalisation).
enum class NormKind {
  None,
  Instance,         // no affine, per item and channel over H×W: no state-dict keys
  BatchEval,        // running statistics, folded into the convolution at load time
  BatchStatistics,  // statistics of each call over N×H×W (BiDAStabilizer's SEA-RAFT): call
                    // it on one image (or one image pair as channels) at a time
};

// A convolution followed by its norm and an activation: out = act(norm(conv(x))).
// The norm's scope holds weight, bias, running_mean, running_var, num_batches_tracked
// for the batch kinds (all declared, so strict loading expects them; BatchStatistics
// reads only weight and bias).
class ConvNorm {
 public:
  ConvNorm(ocl::Runtime& rt, const ParamScope& conv, const ParamScope& norm, NormKind kind, int in, int out,
           int kernel, int stride = 1);

  ocl::Shape outputShape(const ocl::Shape& input) const { return conv_.outputShape(input); }
  int outChannels() const { return conv_.outChannels(); }
  // out may be a channel view; x must not share elements with out.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out, ops::Act act,
                      const ocl::Events& wait = {}) const;
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x, ops::Act act) const;

 private:
  static ops::Conv2d build(ocl::Runtime& rt, const ParamScope& conv, const ParamScope& norm, NormKind kind, int in,
                           int out, int kernel, int stride, ocl::Tensor& gamma, ocl::Tensor& beta);
  NormKind kind_;
  ocl::Tensor gamma_, beta_;  // BatchStatistics only
  ops::Conv2d conv_;
};

}  // namespace bidacl::net
