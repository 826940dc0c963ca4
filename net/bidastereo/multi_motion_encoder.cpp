#include "net/bidastereo/multi_motion_encoder.h"

#include <algorithm>

#include "net/bidastereo/scale_state.h"
#include "net/conv_params.h"
#include "net/ops/elementwise.h"
#include "net/ops/warp.h"

namespace bidacl::net {
namespace {

constexpr int kGroup = 9, kC1 = 96, kC2 = 192, kF1 = 128, kF2 = 64, kOut = 126 + kHiddenState;
constexpr int kCatIn = kC2 + kF2 + 3 * kHiddenState;  // 400

}  // namespace

MultiMotionEncoder::MultiMotionEncoder(ocl::Runtime& rt, const ParamScope& scope)
    : init_(scope.get("init_hidden_state", {1, 1, kHiddenState, 1, 1}).data),
      convc1_(loadConv2d(rt, scope.sub("convc1"), kGroup, kC1, 1)),
      convc2_(loadConv2d(rt, scope.sub("convc2"), 3 * kC1, kC2, 3)),
      convf1_(loadConv2d(rt, scope.sub("convf1"), 2, kF1, 7)),
      convf2_(loadConv2d(rt, scope.sub("convf2"), kF1, kF2, 3)),
      conv_(loadConv2d(rt, scope.sub("conv"), kCatIn, kOut, 3)) {}

void MultiMotionEncoder::forward(ocl::Queue& q, const ocl::Tensor& corr, const ocl::Tensor& disp,
                                 const ocl::Tensor& mhs, const ocl::Tensor& flowsForward,
                                 const ocl::Tensor& flowsBackward, int t0, const ocl::Tensor& out) const {
  ocl::Runtime& rt = *q.runtime;
  const int n = static_cast<int>(corr.dim(0)), frames = static_cast<int>(mhs.dim(0));
  const int64_t h = corr.dim(2), w = corr.dim(3);

  // convc1 on each 9-channel group: the groups as items, so the 288-channel concat is
  // the per-frame view of the result (group-major, as the release concatenates).
  ocl::Tensor groups(rt, {3 * n, kC1, h, w});
  convc1_.forward(q, corr.reshaped({3 * n, kGroup, h, w}), groups, ops::Act::GELU);

  ocl::Tensor cat(rt, {n, kCatIn, h, w});
  convc2_.forward(q, groups.reshaped({n, 3 * kC1, h, w}), cat.channels(0, kC2), ops::Act::ReLU);
  ocl::Tensor f1(rt, {n, kF1, h, w});
  convf1_.forward(q, disp, f1, ops::Act::ReLU);
  convf2_.forward(q, f1, cat.channels(kC2, kF2), ops::Act::ReLU);

  const int mfwd = kC2 + kF2, mbwd = mfwd + kHiddenState, mown = mbwd + kHiddenState;
  const ocl::Tensor fwd = cat.channels(mfwd, kHiddenState), bwd = cat.channels(mbwd, kHiddenState);
  // Mfwd: frames t ≥ 1 from t−1; frame 0 its own.
  const int a = std::max(t0, 1), na = t0 + n - a;
  if (t0 == 0) ops::copy(q, mhs.items(0, 1), fwd.items(0, 1));
  if (na > 0) ops::warp(q, mhs.items(a - 1, na), flowsForward.items(a - 1, na), fwd.items(a - t0, na));
  // Mbwd: frames t ≤ T−2 from t+1; the last frame its own.
  const int nb = std::min(t0 + n, frames - 1) - t0;
  if (nb > 0) ops::warp(q, mhs.items(t0 + 1, nb), flowsBackward.items(t0, nb), bwd.items(0, nb));
  if (t0 + n == frames) ops::copy(q, mhs.items(frames - 1, 1), bwd.items(n - 1, 1));
  ops::copy(q, mhs.items(t0, n), cat.channels(mown, kHiddenState));

  conv_.forward(q, cat, out, ops::Act::ReLU);
}

}  // namespace bidacl::net
