#pragma once
#include "cl/runtime.h"
#include "net/ops/activation.h"
#include "net/reference/host_tensor.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// PyTorch's ConvTranspose2d / ConvTranspose3d with kernel 4, stride 2, padding 1: the
// exact ×2 up-sampling of every spatial (and, 3-D, frame) dimension that all of IGEV's
// transposed convolutions are (docs/release-conventions.md#convolutions), with the bias and activation fused:
//   out = act(convT(x) + bias).
// x and out may be channel views (batch stride above the item); x must not share
// elements with out.
class ConvTranspose2x {
 public:
  // weight (C, O, 4, 4) or (C, O, 4, 4, 4) in PyTorch's layout (in channels first); the
  // rank decides 2-D (NCHW tensors) or 3-D (N,C,T,H,W); bias (O) or empty.
  ConvTranspose2x(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias = {});

  ocl::Shape outputShape(const ocl::Shape& input) const;
  ::cl::Event forward(Queue& q, const Tensor& x, const Tensor& out, Act act = Act::None,
                      const Events& wait = {}) const;

  int inChannels() const { return in_; }
  int outChannels() const { return out_; }

 private:
  int rank_, in_, out_;
  Tensor weight_, bias_;
};

}  // namespace bidacl::ops
