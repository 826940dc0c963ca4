#pragma once
#include "cl/runtime.h"

namespace bidacl::net {

// Channel layout of the GRU tensor (1, kGruChannels, T, h, w): the hidden state net,
// then x = concat(inp, motion features), then room for r·net, then for q, so that
// SKSepConvGRU3D's concat(net, x) and concat(x, r·net) are contiguous channel views and
// nothing is copied to build them. The gates live in the last two slots too (z where
// r·net was once q is computed), and after the GRU those 256 channels hold the flow
// head's hidden layer, so the update needs no other full-size scratch.
constexpr int kHidden = 128;   // net, inp
constexpr int kMotion = 128;   // 126 motion features + the disparity-flow
constexpr int kGruInp = kHidden;
constexpr int kGruMotion = kHidden * 2;
constexpr int kGruGated = kHidden * 3;  // r·net, then z
constexpr int kGruQ = kHidden * 4;      // the large gates' hidden layer, then q
constexpr int kGruChannels = kHidden * 5;
constexpr int kZPart = 32;  // output channels of step 1's z gate computed at a time
constexpr int kHiddenState = 48;  // the motion hidden state M of MultiMotionEncoder
constexpr int kCorr = 27;         // TFCL: 3 right maps × 9 taps

// The buffers of one scale of the cascade (1/16, 1/8 or 1/4), allocated when the scale
// starts and reused by all its iterations. Per-frame tensors are (T, C, h, w); the GRU
// and the flow head work on B, C, T, H, W with B = 1.
struct ScaleState {
  ScaleState(ocl::Runtime& rt, int frames, int h, int w);

  int frames, h, w;
  ocl::Tensor gru;      // (1, 640, T, h, w), layout above
  ocl::Tensor zPart;    // (1, kZPart, T, h, w): a part of step 1's z gate
  ocl::Tensor delta;    // (1, 2, T, h, w): the flow head's output
  ocl::Tensor disp;     // (T, 2, h, w): disparity-flow; channel 1 (y) stays 0
  ocl::Tensor mhs;      // (T, 48, h, w): M
  // UpdateBlock::motion on frames [t0, t0+n) reads the old M of frames t0−1 and t0+n, so
  // a chunk's new M waits here until the next chunk has read the old one (one chunk of
  // M instead of a second copy for all frames); UpdateBlock::update writes the last.
  ocl::Tensor pendingM;
  int pendingT0 = 0;
  ocl::Tensor flowsForward, flowsBackward;  // (T−1, 2, h, w) at this scale (set by the cascade; empty when T = 1)

  ocl::Tensor net() const { return gru.channels(0, kHidden); }
  ocl::Tensor inp() const { return gru.channels(kGruInp, kHidden); }
  ocl::Tensor flowHeadHidden() const { return gru.channels(kGruGated, 2 * kHidden); }
  const ocl::Tensor& hiddenState() const { return mhs; }
};

// Frames [t0, t0+n) of a (1, C, T, h, w) tensor or channel view, as the (C, n, h, w)
// view that transposeNC exchanges with per-frame (n, C, h, w) tensors.
ocl::Tensor frameRange(const ocl::Tensor& bcthw, int t0, int n);

}  // namespace bidacl::net
