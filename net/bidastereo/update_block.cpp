#include "net/bidastereo/update_block.h"

#include "net/ops/copy.h"

namespace bidacl::net {
namespace {

constexpr int kMaskHidden = 256, kMask = 9 * 4 * 4;
constexpr int kMotionFeatures = kMotion - 2;

// The release multiplies the mask by 0.25; a power of two folds into the conv exactly.
ref::HostTensor quarter(ref::HostTensor t) {
  for (float& v : t.data) v *= 0.25f;
  return t;
}

}  // namespace

UpdateBlock::UpdateBlock(ocl::Runtime& rt, const ParamScope& scope)
    : encoder_(rt, scope.sub("encoder")),
      gru_(rt, scope.sub("gru")),
      flowHead_(rt, scope.sub("flow_head")),
      mask0_(rt, scope.sub("mask.0").get("weight", {kMaskHidden, kHidden, 3, 3}),
             scope.sub("mask.0").get("bias", {kMaskHidden})),
      mask2_(rt, quarter(scope.sub("mask.2").get("weight", {kMask, kMaskHidden, 1, 1})),
             quarter(scope.sub("mask.2").get("bias", {kMask}))) {}

void UpdateBlock::motion(ocl::Queue& q, ScaleState& s, const ocl::Tensor& corr, int t0) const {
  ocl::Runtime& rt = *q.runtime;
  const int n = static_cast<int>(corr.dim(0));
  const ocl::Tensor disp = s.disp.items(t0, n);
  ocl::Tensor out(rt, {n, kMotionFeatures + kHiddenState, s.h, s.w});
  encoder_.forward(q, corr, disp, s.hiddenState(), s.flowsForward, s.flowsBackward, t0, out);
  const ocl::Tensor motion = s.gru.channels(kGruMotion, kMotion);
  ops::transposeNC(q, out.channels(0, kMotionFeatures), frameRange(motion.channels(0, kMotionFeatures), t0, n));
  ops::transposeNC(q, disp, frameRange(motion.channels(kMotionFeatures, 2), t0, n));
  ocl::Tensor m(rt, {n, kHiddenState, s.h, s.w});
  ops::copy(q, out.channels(kMotionFeatures, kHiddenState), m);
  writePendingM(q, s);
  s.pendingM = m;
  s.pendingT0 = t0;
}

void UpdateBlock::writePendingM(ocl::Queue& q, ScaleState& s) {
  if (s.pendingM.empty()) return;
  ops::copy(q, s.pendingM, s.mhs.items(s.pendingT0, s.pendingM.dim(0)));
  s.pendingM = ocl::Tensor();
}

void UpdateBlock::update(ocl::Queue& q, ScaleState& s) const {
  writePendingM(q, s);
  gru_.forward(q, s.gru, s.zPart);
  flowHead_.forward(q, s.net(), s.flowHeadHidden(), s.delta);
  const ocl::Tensor dx = s.disp.channels(0, 1);
  ocl::Tensor delta(*q.runtime, {s.frames, 1, s.h, s.w});
  ops::transposeNC(q, s.delta.channels(0, 1).reshaped({1, s.frames, s.h, s.w}), delta);
  ops::axpby(q, dx, delta, dx);
}

ocl::Tensor UpdateBlock::mask(ocl::Queue& q, const ScaleState& s, int t0, int n) const {
  ocl::Runtime& rt = *q.runtime;
  ocl::Tensor net(rt, {n, kHidden, s.h, s.w}), hidden(rt, {n, kMaskHidden, s.h, s.w}), out(rt, {n, kMask, s.h, s.w});
  ops::transposeNC(q, frameRange(s.net(), t0, n), net);
  mask0_.forward(q, net, hidden, ops::Act::ReLU);
  mask2_.forward(q, hidden, out);
  return out;
}

}  // namespace bidacl::net
