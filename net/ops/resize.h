#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// F.interpolate(x, size=out's H×W, mode='bilinear', align_corners) on every H×W plane
// of an NCHW (or N,C,T,H,W) tensor, values multiplied by valueScale. align_corners=True
// is the flow / disparity / hidden-state resize of the BiDA networks (docs/release-conventions.md#resizing): a
// flow going from 1/4 to 1/8 resolution uses valueScale 0.5. With align_corners=False
// the ratio is in/out. x and out may be views.
::cl::Event resizeBilinear(Queue& q, const Tensor& x, const Tensor& out, bool alignCorners = true,
                           float valueScale = 1.f, const Events& wait = {});

// F.interpolate(x, scale_factor=s, mode='bilinear', align_corners) with
// recompute_scale_factor unset: out has ⌊H·s⌋×⌊W·s⌋ and, for align_corners=False, the
// ratio is 1/s itself (not in/out), so source index = max(0, (d + ½)/s − ½). For s = ½
// (SEA-RAFT's pyramid) that is 2d + ½: the mean of each 2×2 block.
::cl::Event resizeBilinearScale(Queue& q, const Tensor& x, const Tensor& out, float scaleFactor,
                                bool alignCorners = false, float valueScale = 1.f, const Events& wait = {});
// The output shape of resizeBilinearScale.
ocl::Shape scaledShape(const ocl::Shape& in, float scaleFactor);

}  // namespace bidacl::ops
