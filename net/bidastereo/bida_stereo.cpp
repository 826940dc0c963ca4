#include "net/bidastereo/bida_stereo.h"

#include <algorithm>
#include <stdexcept>

#include "net/ops/copy.h"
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

void BiDAStereo::pairFlows(ocl::Queue& q, const ocl::Tensor& a, const ocl::Tensor& b, const ocl::Tensor& forward,
                           const ocl::Tensor& backward) const {
  ops::resizeBilinear(q, raft_.forward(q, a, b, kRaftIters), backward, true, 0.25f);
  ops::resizeBilinear(q, raft_.forward(q, b, a, kRaftIters), forward, true, 0.25f);
}

void BiDAStereo::flows(ocl::Queue& q, const ocl::Tensor& right, ocl::Tensor& forward, ocl::Tensor& backward) const {
  ocl::Runtime& rt = *q.runtime;
  const int64_t pairs = right.dim(0) - 1, h4 = right.dim(2) / 4, w4 = right.dim(3) / 4;
  forward = ocl::Tensor(rt, {pairs, 2, h4, w4});
  backward = ocl::Tensor(rt, {pairs, 2, h4, w4});
  for (int64_t i = 0; i < pairs; ++i)
    pairFlows(q, right.items(i, 1), right.items(i + 1, 1), forward.items(i, 1), backward.items(i, 1));
}

ocl::Tensor BiDAStereo::padded(ocl::Queue& q, const ocl::Tensor& images) const {
  const ops::Padding pad = ops::inputPadderPadding(images.dim(2), images.dim(3), kDivisor);
  if (pad.none()) return images;
  ocl::Tensor out(*q.runtime, ops::paddedShape(images.shape(), pad));
  ops::pad(q, images, out, pad);
  return out;
}

ocl::Tensor BiDAStereo::frameFeatures(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right) const {
  requireVideo(left, right);
  const ocl::Tensor l = padded(q, left), r = padded(q, right);
  ocl::Tensor both(*q.runtime, {2, 3, l.dim(2), l.dim(3)});
  ops::copy(q, l, both.items(0, 1));
  ops::copy(q, r, both.items(1, 1));
  return fnet_.forward(q, both);
}

ocl::Tensor BiDAStereo::refine(ocl::Queue& q, const FrameFeatures& left, const FrameFeatures& right,
                               const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward, int iters,
                               int64_t height, int64_t width, Tap tap) const {
  ocl::Tensor out = cascade_.forward(q, left, right, flowsForward, flowsBackward, iters, tap);
  const ops::Padding pad = ops::inputPadderPadding(height, width, kDivisor);
  if (pad.none()) return out;
  ocl::Tensor cropped(*q.runtime, {out.dim(0), 1, height, width});
  ops::unpad(q, out, cropped, pad);
  return cropped;
}

ocl::Tensor BiDAStereo::forward(ocl::Queue& q, ocl::Tensor left, ocl::Tensor right, int iters, Tap tap) const {
  requireVideo(left, right);
  const int64_t height = left.dim(2), width = left.dim(3);
  left = padded(q, left);
  right = padded(q, right);
  ocl::Tensor flowsForward, flowsBackward;
  if (right.dim(0) > 1) flows(q, right, flowsForward, flowsBackward);
  const ocl::Tensor leftFeatures = fnet_.forward(q, left), rightFeatures = fnet_.forward(q, right);
  left = right = ocl::Tensor();
  tap(q, "fnet_left", leftFeatures);
  tap(q, "fnet_right", rightFeatures);
  tap(q, "flows_forward", flowsForward);
  tap(q, "flows_backward", flowsBackward);
  return refine(q, leftFeatures, rightFeatures, flowsForward, flowsBackward, iters, height, width, tap);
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
