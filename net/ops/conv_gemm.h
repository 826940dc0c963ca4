#pragma once
#include "net/ops/conv_core.h"

namespace bidacl::ops::gemm {

// Convolutions as im2col and matrix products over packed panels (kernels/conv_panels.cl)
// for a CPU: ungrouped, one frame tap, and either stride 1 with a kernel of one row or
// one column (1×1, 1×k, k×1: RAFT's SepConvGRU, BiDAStereo's separable 3-D convs once
// folded) or stride 2 with any kernel (the encoders' downsampling 3×3 and 1×1 convs).
// Each tap's inputs are copied once into panels of 16 output pixels × all input
// channels, so the products read contiguous streams instead of C channel planes; a
// kernel of one row copies one row segment per block that all its taps read.
bool eligible(const ConvShape& s);

// out = act(conv(x) + bias + res), as ConvCore::run, with weights packed by output
// channel blocks of p.ob ([O/ob][C][taps][ob], as the direct path's).
::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                const ocl::Events& wait);

}  // namespace bidacl::ops::gemm
