#include "net/bidastereo/tfcl.h"

#include <algorithm>
#include <stdexcept>

#include "net/ops/elementwise.h"
#include "net/ops/pool.h"
#include "net/ops/warp.h"

namespace bidacl::net {

TFCL::TFCL(FrameFeatures left, FrameFeatures right, const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward)
    : left4_(left), right4_(right), forward4_(flowsForward), backward4_(flowsBackward), left_(left), right_(right) {
  const ocl::Shape l{left.frames(), left.channels(), left.height(), left.width()},
      r{right.frames(), right.channels(), right.height(), right.width()};
  if (l != r)
    throw std::invalid_argument("TFCL: left features " + ocl::shapeString(l) + " vs right " + ocl::shapeString(r));
  if (left.frames() > 1 && (flowsForward.empty() || flowsForward.dim(0) != left.frames() - 1))
    throw std::invalid_argument("TFCL: " + std::to_string(left.frames()) + " frames need " +
                                std::to_string(left.frames() - 1) + " flows each way");
}

ocl::Tensor TFCL::pooled(ocl::Queue& q, const ocl::Tensor& x) const {
  if (factor_ == 1) return x;
  const ops::PoolParams p = ops::PoolParams::square(factor_, factor_);
  ocl::Tensor out(*q.runtime, ops::avgPoolShape(x.shape(), p));
  ops::avgPool(q, x, out, p);
  return out;
}

FrameFeatures TFCL::pooled(ocl::Queue& q, const FrameFeatures& x) const {
  if (factor_ == 1) return x;
  const ops::PoolParams p = ops::PoolParams::square(factor_, factor_);
  ocl::Tensor out(*q.runtime, ops::avgPoolShape({x.frames(), x.channels(), x.height(), x.width()}, p));
  for (int t = 0; t < x.frames(); ++t) ops::avgPool(q, x.range(q, t, 1), out.items(t, 1), p);
  return out;
}

void TFCL::setScale(ocl::Queue& q, int factor) {
  factor_ = factor;
  left_ = right_ = FrameFeatures();
  left_ = pooled(q, left4_);
  right_ = pooled(q, right4_);
}

ocl::Tensor TFCL::aligned(ocl::Queue& q, int t0, int n, bool fromPrevious) const {
  const int frames = right4_.frames();
  ocl::Tensor a(*q.runtime, {n, right4_.channels(), right4_.height(), right4_.width()});
  if (fromPrevious) {
    const int first = std::max(t0, 1), m = t0 + n - first;
    if (t0 == 0) ops::copy(q, right4_.range(q, 0, 1), a.items(0, 1));
    if (m > 0) ops::warp(q, right4_.range(q, first - 1, m), forward4_.items(first - 1, m), a.items(first - t0, m));
  } else {
    const int m = std::min(t0 + n, frames - 1) - t0;
    if (m > 0) ops::warp(q, right4_.range(q, t0 + 1, m), backward4_.items(t0, m), a.items(0, m));
    if (t0 + n == frames) ops::copy(q, right4_.range(q, frames - 1, 1), a.items(n - 1, 1));
  }
  return pooled(q, a);
}

void TFCL::forward(ocl::Queue& q, const ocl::Tensor& disp, int t0, const ocl::Tensor& out,
                   ops::CorrWindow window) const {
  const int n = static_cast<int>(out.dim(0));
  const ocl::Tensor left = left_.range(q, t0, n);
  ops::warpLocalCorrelation(q, left, right_.range(q, t0, n), disp, out.channels(0, 9), window);
  ops::warpLocalCorrelation(q, left, aligned(q, t0, n, true), disp, out.channels(9, 9), window);
  ops::warpLocalCorrelation(q, left, aligned(q, t0, n, false), disp, out.channels(18, 9), window);
}

}  // namespace bidacl::net
