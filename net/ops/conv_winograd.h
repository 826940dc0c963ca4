#pragma once
#include <vector>

#include "net/ops/conv_core.h"

namespace bidacl::ops::winograd {

// The Winograd convolution F(4×4, 3×3) (kernels/conv_winograd.cl): a 3×3, stride-1,
// ungrouped 2-D convolution as an input transform, 36 matrix products (conv_direct
// with WEIGHT_ITEMS) and an output transform, 2.25× the input's and the output's
// values of scratch per chunk of tiles instead of 4× the multiplications.
bool eligible(const ConvShape& s);

// The weights G·g·Gᵀ of each (output, input) channel pair, packed for conv_direct's
// 1×1 blocks of ob output channels, item ξ after item ξ: [36][O/ob][C][ob].
std::vector<float> transformWeights(const std::vector<float>& weight, int outChannels, int inChannels, int ob);

// out = act(conv(x) + bias + res), as ConvCore::run, with the weights of
// transformWeights and `zeros` (at least ⌈O/ob⌉·ob zeros) as the products' bias.
struct Launch {
  const ocl::Tensor& x;
  const ConvImages& xi;
  const ocl::Tensor& weights;
  const ocl::Tensor& bias;
  const ocl::Tensor& zeros;
  const ocl::Tensor& out;
  const ConvImages& oi;
  const ocl::Tensor* res;
  int resNs;
};
::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const Launch& l,
                const ocl::Events& wait);

}  // namespace bidacl::ops::winograd
