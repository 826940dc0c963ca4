#pragma once
#include <vector>

#include "net/ops/conv_core.h"

namespace bidacl::ops::winograd {

// The Winograd convolution F(4×4, 3×3) (kernels/conv_winograd.cl): an ungrouped
// convolution of 3×3 taps, stride 1, over each frame (and any kt taps over frames, at
// frame stride 1) as an input transform, 36 products (kt taps over the transformed
// frames) and an output transform: a quarter of the
// multiplications, for a chunk's scratch of 2.25× its input and output values.
bool eligible(const ConvShape& s);

// Whether an eligible layer of one frame tap can run fused (winograd_fused): a block of
// 16 tiles transformed, multiplied and transformed back by one work-item, its 36·C
// transformed input vectors in local memory (localBytes: the device's). On Zen 2 with
// PoCL (512 KiB of local memory: C ≤ 227) it took 0.5–0.7× the three passes' time on
// the networks' layers of 16 to 192 channels from 16×32 to 256×512 pixels, all but the
// smallest: 64→64 at 16×32 (four work-items) 1.2×.
bool fusable(const ConvShape& s, size_t localBytes);
size_t fusedLocalBytes(int inChannels);

// The weights G·g·Gᵀ of each (output channel, input channel, frame tap), packed for
// the products' blocks of ob output channels, item ξ after item ξ: [36][O/ob][C][kt][ob].
// weight: PyTorch's (O, C, kt, 3, 3).
std::vector<float> transformWeights(const std::vector<float>& weight, int outChannels, int inChannels, int kt,
                                    int ob);

// A second layer of the same geometry over channels c0 … C−1 of the main layer's input, with
// its own weights (transformWeights, blocked by plan.ob), bias, residual, activation
// and output (launch.x and launch.xi unused): run() multiplies it from the same
// transformed input. The GRU's convq reads concat(r·h, x): its x half beside convz and
// convr, which read concat(h, x), saves transforming x twice (net/raft_family/conv_gru.h).
struct Companion {
  const ConvPlan& plan;
  Act act;
  const ConvLaunch& launch;
  int c0;
};

// Whether run() can take a companion beside plan p: the staged passes (a fused plan
// keeps its transformed input in local memory).
bool takesCompanion(const ConvPlan& p);

// out = act(conv(x) + bias + res), as ConvCore::run, with the weights of
// transformWeights; and the companion's, where given (takesCompanion(p)).
::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                const ocl::Events& wait, const Companion* companion = nullptr);

}  // namespace bidacl::ops::winograd
