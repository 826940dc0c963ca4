#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// RAFT's convex upsampling by `rate` (docs/release-conventions.md#convex-upsampling): out(y·r+i, x·r+j)
// = Σ_k softmax_k(mask channels k·r² + i·r + j at (y, x)) · valueScale · flow at the k-th 3×3 neighbour
// of (y, x), k = (dy+1)·3 + (dx+1), zero outside the map (unfold semantics). flow (N,F,H,W) with any F
// (2 for flows, 1 for disparities, 4 for SEA-RAFT's info); mask (N,9r²,H,W); out (N,F,rH,rW).
// valueScale is r for flows (their values are in low-resolution pixels) and 1 for values that do not
// scale (SEA-RAFT's info). Views are allowed.
::cl::Event convexUpsample(Queue& q, const Tensor& flow, const Tensor& mask, const Tensor& out, int rate,
                           float valueScale, const Events& wait = {});

// IGEV's context_upsample (third_party/IGEV-Stereo/core/submodule.py):
// out(Y, X) = Σ_k softmax_k(logits(Y, X)) · valueScale · disp at the k-th 3×3 neighbour
// (zero outside, k = (dy+1)·3 + (dx+1)) of the low-resolution pixel (⌊Y/r⌋, ⌊X/r⌋).
// disp (N,1,H,W), logits (N,9,rH,rW), out (N,1,rH,rW); views allowed.
::cl::Event contextUpsample(Queue& q, const Tensor& disp, const Tensor& logits, const Tensor& out, int rate,
                            float valueScale, const Events& wait = {});

}  // namespace bidacl::ops
