#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// Softmax over dimension 1 (channels) of an NCHW tensor, per pixel. x and out of one
// shape; either may be a channel view; out may alias x.
::cl::Event softmaxChannels(Queue& q, const Tensor& x, const Tensor& out, const Events& wait = {});

// IGEV's disparity_regression(softmax(logits, dim 1)): per pixel Σ_d d · softmax_d over
// the D channels of x (N, D, H, W), d = 0 … D−1; out (N, 1, H, W). Views allowed.
::cl::Event disparityRegression(Queue& q, const Tensor& x, const Tensor& out, const Events& wait = {});

}  // namespace bidacl::ops
