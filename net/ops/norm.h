#pragma once
#include "cl/runtime.h"
#include "net/ops/activation.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// Instance norm without affine (RAFT / BiDAStereo encoders): per item and channel over
// H×W, biased variance, then the fused epilogue (None or ReLU). x and out NCHW of one shape; either may
// be a channel view; out may alias x.
::cl::Event instanceNorm(Queue& q, const Tensor& x, const Tensor& out, Act act = Act::None, float eps = 1e-5f,
                         const Events& wait = {});

// Batch norm normalising with the statistics of this call (BiDAStabilizer's SEA-RAFT,
// docs/release-conventions.md#normalisation): per channel over N×H×W, biased variance, then
// weight[c]·x̂ + bias[c] and the epilogue. weight and bias hold C values. Views and aliasing as
// instanceNorm.
::cl::Event batchNormBatchStats(Queue& q, const Tensor& x, const Tensor& weight, const Tensor& bias,
                                const Tensor& out, Act act = Act::None, float eps = 1e-5f, const Events& wait = {});

// LayerNorm over the channels of each pixel of an NCHW tensor (SEA-RAFT's ConvNeXt
// `norm`, there applied on NHWC): biased variance over C, then weight[c]·x̂ + bias[c].
// Views and aliasing as instanceNorm.
::cl::Event layerNormChannels(Queue& q, const Tensor& x, const Tensor& weight, const Tensor& bias,
                              const Tensor& out, float eps = 1e-6f, const Events& wait = {});

}  // namespace bidacl::ops
