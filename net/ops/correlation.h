#pragma once
#include <vector>

#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// ---- BiDAStereo's TFCL local correlation ----

// The 9-tap windows of TFCL: 1×9 (dx −4..4) or 3×3; output channel = row·width + col.
enum class CorrWindow { Row1x9, Box3x3 };

// out[9m + k](p) = mean over C of left(p) · R'(p + r_k), R' = right with edge replication.
// left (N,C,H,W); right (M·N,C,H,W): right item m·N + n is correlated with left item n
// and fills out channels [9m, 9m+9) of item n (BiDAStereo's three right maps stacked as
// all R, all Rfwd, all Rbwd give its 27 channels in one call); out (N,9M,H,W). Views
// are allowed for all tensors.
::cl::Event localCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& out, CorrWindow window,
                             const Events& wait = {});

// TFCL as the release computes it, in one pass: right first sampled at (x + d(p), y) as
// warpHorizontal does (zeros outside), the sampled map then edge-replicated and
// correlated as above. disp (N,1|2,H,W), channel 0 = horizontal disparity-flow.
::cl::Event warpLocalCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& disp,
                                 const Tensor& out, CorrWindow window, const Events& wait = {});

// ---- RAFT-family correlation pyramids (radius 4) ----

// All-pairs correlation of f1, f2 (N,C,H,W each, possibly of different H, W) scaled by
// 1/√C, level 0 of shape (N, H1·W1, H2, W2) (channel = query pixel of f1), level i the
// 2×2 average pooling (floor sizes) of level i−1 over the second map's positions (RAFT).
// SEA-RAFT recomputes level i from f2 resized ×0.5 (bilinear, align_corners=False) i
// times; that resize is exactly the same 2×2 average and the correlation is linear in
// f2, so this pyramid serves SEA-RAFT too (up to rounding).
struct CorrPyramid {
  std::vector<Tensor> levels;
  int h1 = 0, w1 = 0;
  ::cl::Event ready;
};
CorrPyramid allPairsPyramid(Queue& q, const Tensor& f1, const Tensor& f2, int levels, const Events& wait = {});

// RAFT's lookup: out[i·81 + (dx+4)·9 + (dy+4)](p) = level i sampled bilinearly (zeros
// outside, pixel centres at integers) at (p + flow(p))/2^i + (dx, dy). flow (N,2,H1,W1),
// out (N, 81·levels, H1, W1), views allowed.
::cl::Event corrLookup(Queue& q, const CorrPyramid& pyramid, const Tensor& flow, const Tensor& out,
                       const Events& wait = {});

// The same lookup without a volume: the correlations of each window are computed from
// the features when looked up. f1 and every level of f2 are kept channel-last,
// (N, h, w, C); level i of f2 is level i−1 average-pooled 2×2 (floor sizes), which
// equals SEA-RAFT's ×0.5 bilinear resize and, by linearity, RAFT's pooled volume. It
// needs C·(H1·W1 + 4/3·H2·W2) floats instead of 4/3·H1·W1·H2·W2 (at 1/8 of 720p: 20 MB
// instead of 1.1 GB). Measured on the 2-core PoCL CPU as the CPU time of all its threads
// (`bidacl selftest --perf --op corrLookup` times these shapes' wall time): at 1/8 of
// 720p the volume takes ~1.4 CPU-s to build and ~32 CPU-ms per lookup, the features
// ~20 ms and ~82 ms per lookup, so this path wins up to ~28 lookups per pyramid (RAFT runs 10
// to 20); at 1/8 of 128×256 the stored volume is cheaper (1 ms, then 0.7 vs 1.7 ms).
struct CorrFeatures {
  Tensor f1;
  std::vector<Tensor> f2;
  float scale = 1.f;  // 1/√C
  ::cl::Event ready;
};
CorrFeatures corrFeatures(Queue& q, const Tensor& f1, const Tensor& f2, int levels, const Events& wait = {});
::cl::Event corrLookup(Queue& q, const CorrFeatures& features, const Tensor& flow, const Tensor& out,
                       const Events& wait = {});

// RAFT-Stereo's 1-D correlation: level 0 (N, H, W1, W2) = Σ_c left·right / √C along rows,
// level i the average pooling 1×2 (stride 2, floor) of level i−1 along x2. IGEV's is the
// same without the 1/√C (CorrScale::None).
struct RowCorrPyramid {
  std::vector<Tensor> levels;
  ::cl::Event ready;
};
enum class CorrScale { InvSqrtC, None };
RowCorrPyramid rowPyramid(Queue& q, const Tensor& left, const Tensor& right, int levels, const Events& wait = {},
                          CorrScale scale = CorrScale::InvSqrtC);

// out[i·9 + dx + 4](y, x) = level i sampled linearly (zeros outside) at (x + flow_x)/2^i + dx
// on row y. flow (N,1|2,H,W1) (channel 0 used), out (N, 9·levels, H, W1), views allowed.
::cl::Event rowLookup(Queue& q, const RowCorrPyramid& pyramid, const Tensor& flow, const Tensor& out,
                      const Events& wait = {});

}  // namespace bidacl::ops
