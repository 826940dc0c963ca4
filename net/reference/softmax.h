#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::ref {

// Softmax over dimension 1 of an NCHW tensor, in double.
HostTensor softmaxChannels(const HostTensor& x);

// Σ_d d · softmax over dimension 1 (d = 0 … D−1), keeping a unit channel: (N,1,H,W).
HostTensor disparityRegression(const HostTensor& x);

}  // namespace bidacl::ref
