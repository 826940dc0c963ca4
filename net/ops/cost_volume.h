#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// IGEV-Stereo's group-wise correlation volume (build_gwc_volume in
// third_party/IGEV-Stereo/core/submodule.py): left, right (N,C,H,W)
// (channel views allowed), C = groups · channels per group; out (N, groups, D, H, W)
// dense, out[g][d][y][x] = mean over the group's channels of left(x) · right(x − d) for
// x ≥ d and 0 for x < d.
::cl::Event groupwiseCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& out, int groups,
                                 const Events& wait = {});

// FeatureAtt's broadcast: out[n][c][d] = volume[n][c][d] · scale[n][c] for every frame d of
// a (N, C, D, H, W) volume and a dense (N, C, H, W) map; volume and out may be channel
// views, out may alias volume.
::cl::Event scaleFrames(Queue& q, const Tensor& volume, const Tensor& scale, const Tensor& out,
                        const Events& wait = {});

}  // namespace bidacl::ops
