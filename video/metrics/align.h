#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::metrics {

// Host alignment A(x, f) (docs/release-conventions.md#alignment): bilinear sampling of each channel of src (C×H×W) at
// p + f(p), align_corners=True (pixel centres at 0..W−1), zeros outside — each of the four
// neighbours outside the image contributes 0, as grid_sample(padding_mode=zeros) does.
// flowU/flowV are the H×W x and y components; dst is C×H×W and must not alias src.
void alignBilinear(const float* src, int channels, int height, int width, const float* flowU,
                   const float* flowV, float* dst);

// The same on N,C,H,W tensors with an N,2,H,W flow (channel 0 = x).
ref::HostTensor align(const ref::HostTensor& x, const ref::HostTensor& flow);

}  // namespace bidacl::metrics
