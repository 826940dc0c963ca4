#include "net/bidastereo/bida_stereo.h"

#include <algorithm>
#include <stdexcept>

#include "net/ops/elementwise.h"
#include "net/ops/pad.h"
#include "net/ops/resize.h"
#include "net/windows.h"

namespace bidacl::net {
namespace {

void requireVideo(const ocl::Tensor& left, const ocl::Tensor& right) {
  if (left.rank() != 4 || left.dim(1) != 3 || left.shape() != right.shape() || left.dim(0) < 1)
    throw std::invalid_argument("BiDAStereo: left and right must be (T,3,H,W) of one shape, got " +
                                ocl::shapeString(left.shape()) + " and " + ocl::shapeString(right.shape()));
}

}  // namespace

BiDAStereo::BiDAStereo(ocl::Runtime& rt, const ParamScope& scope, int frameChunk)
    : fnet_(rt, scope.sub("fnet"), frameChunk), raft_(rt, scope.sub("raft.model")), cascade_(rt, scope, frameChunk) {}

void BiDAStereo::flows(ocl::Queue& q, const ocl::Tensor& right, ocl::Tensor& forward, ocl::Tensor& backward) const {
  ocl::Runtime& rt = *q.runtime;
  const int64_t pairs = right.dim(0) - 1, h4 = right.dim(2) / 4, w4 = right.dim(3) / 4;
  forward = ocl::Tensor(rt, {pairs, 2, h4, w4});
  backward = ocl::Tensor(rt, {pairs, 2, h4, w4});
  for (int64_t i = 0; i < pairs; ++i) {
    const ocl::Tensor a = right.items(i, 1), b = right.items(i + 1, 1);
    ops::resizeBilinear(q, raft_.forward(q, a, b, kRaftIters), backward.items(i, 1), true, 0.25f);
    ops::resizeBilinear(q, raft_.forward(q, b, a, kRaftIters), forward.items(i, 1), true, 0.25f);
  }
}

ocl::Tensor BiDAStereo::forwardPadded(ocl::Queue& q, ocl::Tensor left, ocl::Tensor right, int iters,
                                      Trace* trace) const {
  ocl::Tensor flowsForward, flowsBackward;
  if (right.dim(0) > 1) flows(q, right, flowsForward, flowsBackward);
  const ocl::Tensor leftFeatures = fnet_.forward(q, left), rightFeatures = fnet_.forward(q, right);
  left = right = ocl::Tensor();
  if (trace) {
    trace->leftFeatures = leftFeatures;
    trace->rightFeatures = rightFeatures;
    trace->flowsForward = flowsForward;
    trace->flowsBackward = flowsBackward;
  }
  return cascade_.forward(q, leftFeatures, rightFeatures, flowsForward, flowsBackward, iters,
                          trace ? &trace->cascade : nullptr);
}

ocl::Tensor BiDAStereo::forward(ocl::Queue& q, ocl::Tensor left, ocl::Tensor right, int iters,
                                Trace* trace) const {
  requireVideo(left, right);
  const ops::Padding pad = ops::inputPadderPadding(left.dim(2), left.dim(3), kDivisor);
  if (pad.none()) return forwardPadded(q, std::move(left), std::move(right), iters, trace);
  ocl::Runtime& rt = *q.runtime;
  ocl::Tensor lp(rt, ops::paddedShape(left.shape(), pad)), rp(rt, lp.shape());
  ops::pad(q, left, lp, pad);
  ops::pad(q, right, rp, pad);
  ocl::Tensor out(rt, {left.dim(0), 1, left.dim(2), left.dim(3)});
  left = right = ocl::Tensor();
  ops::unpad(q, forwardPadded(q, std::move(lp), std::move(rp), iters, trace), out, pad);
  return out;
}

ocl::Tensor BiDAStereo::forwardBatchTest(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters,
                                         int kernelSize) const {
  requireVideo(left, right);
  ocl::Runtime& rt = *q.runtime;
  const int frames = static_cast<int>(left.dim(0));
  const WindowPlan plan = bidastereoWindows(frames, kernelSize);
  ocl::Tensor out(rt, {frames, 1, left.dim(2), left.dim(3)});
  for (const Window& w : plan.windows) {
    // Frames past the end are the release's appended copy of the last frame.
    const int real = std::min(w.length, frames - w.start);
    ocl::Tensor wl(rt, {w.length, 3, left.dim(2), left.dim(3)}), wr(rt, wl.shape());
    ops::copy(q, left.items(w.start, real), wl.items(0, real));
    ops::copy(q, right.items(w.start, real), wr.items(0, real));
    for (int l = real; l < w.length; ++l) {
      ops::copy(q, left.items(frames - 1, 1), wl.items(l, 1));
      ops::copy(q, right.items(frames - 1, 1), wr.items(l, 1));
    }
    const ocl::Tensor disp = forward(q, std::move(wl), std::move(wr), iters);
    for (size_t i = 0; i < w.emit.size(); ++i) ops::copy(q, disp.items(w.local[i], 1), out.items(w.emit[i], 1));
  }
  // |x| = ReLU(x) + ReLU(−x): the release returns the disparity's magnitude.
  ocl::Tensor positive(rt, out.shape());
  ops::activation(q, out, positive, ops::Act::ReLU);
  ops::affine(q, out, out, -1.f, 0.f, ops::Act::ReLU);
  ops::axpby(q, positive, out, out);
  return out;
}

}  // namespace bidacl::net
