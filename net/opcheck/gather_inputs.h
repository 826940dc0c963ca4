#pragma once
#include <random>

#include "cl/runtime.h"
#include "net/reference/host_tensor.h"

namespace bidacl::opcheck {

// Flows (N, C, H, W) (channel 0 horizontal, 1 vertical) that exercise a sampler's edge
// cases: a quarter integer-valued, a quarter landing exactly on or just beyond a border
// (−1, −0.5, 0, size−1, size−0.5, size) and the rest anywhere within 1.5 image sizes, so
// many taps fall outside.
ref::HostTensor awkwardFlow(std::mt19937& rng, ocl::Shape shape);

// A smooth field (N, C, H, W) per item and channel: offset + sx·x + sy·y + noise, with
// offset within centre ± offset, slopes within ±slope and noise within ±noise. Flows and
// disparities the networks produce look like this; a small slope keeps the explicitly
// vectorised gathers on their fast path, a large offset carries samples off the image.
ref::HostTensor smoothField(std::mt19937& rng, ocl::Shape shape, float offset, float slope, float noise,
                            float centre = 0.f);

}  // namespace bidacl::opcheck
