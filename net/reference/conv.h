#pragma once
#include <array>

#include "net/ops/activation.h"
#include "net/reference/host_tensor.h"

namespace bidacl::ref {

// act(conv(x) + bias + residual) on N,C,T,H,W tensors with weight (O, C/groups, kt, kh,
// kw), zero padding, any strides and groups; bias (O) or empty, residual shaped like
// the output or null. Accumulates in double.
HostTensor conv3d(const HostTensor& x, const HostTensor& w, const HostTensor& bias, std::array<int, 3> stride,
                  std::array<int, 3> pad, int groups, ops::Act act, const HostTensor* residual);

// The same on NCHW tensors with weight (O, C/groups, kh, kw).
HostTensor conv2d(const HostTensor& x, const HostTensor& w, const HostTensor& bias, std::array<int, 2> stride,
                  std::array<int, 2> pad, int groups, ops::Act act, const HostTensor* residual);

// PyTorch's ConvTranspose2d / ConvTranspose3d on NCHW or N,C,T,H,W tensors: weight
// (C, O, k…) of the input's rank, the same stride and zero padding in every dimension,
// then bias (O, or empty) and act. Scatters in double.
HostTensor convTranspose(const HostTensor& x, const HostTensor& w, const HostTensor& bias, int stride, int pad,
                         ops::Act act);

// Eval-mode batch norm over dim 1 of an N,C,… tensor.
HostTensor batchNorm(const HostTensor& x, const HostTensor& gamma, const HostTensor& beta, const HostTensor& mean,
                     const HostTensor& var, double eps);

}  // namespace bidacl::ref
