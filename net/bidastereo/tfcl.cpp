#include "net/bidastereo/tfcl.h"

#include <algorithm>
#include <stdexcept>

#include "net/ops/elementwise.h"
#include "net/ops/pool.h"
#include "net/ops/warp.h"

namespace bidacl::net {

TFCL::TFCL(const ocl::Tensor& left, const ocl::Tensor& right, const ocl::Tensor& flowsForward,
           const ocl::Tensor& flowsBackward)
    : left4_(left), right4_(right), forward4_(flowsForward), backward4_(flowsBackward), left_(left), right_(right) {
  if (left.shape() != right.shape())
    throw std::invalid_argument("TFCL: left features " + ocl::shapeString(left.shape()) + " vs right " +
                                ocl::shapeString(right.shape()));
  if (left.dim(0) > 1 && (flowsForward.empty() || flowsForward.dim(0) != left.dim(0) - 1))
    throw std::invalid_argument("TFCL: " + std::to_string(left.dim(0)) + " frames need " +
                                std::to_string(left.dim(0) - 1) + " flows each way");
}

ocl::Tensor TFCL::pooled(ocl::Queue& q, const ocl::Tensor& x) const {
  if (factor_ == 1) return x;
  const ops::PoolParams p = ops::PoolParams::square(factor_, factor_);
  ocl::Tensor out(*q.runtime, ops::avgPoolShape(x.shape(), p));
  ops::avgPool(q, x, out, p);
  return out;
}

void TFCL::setScale(ocl::Queue& q, int factor) {
  factor_ = factor;
  left_ = ocl::Tensor();
  right_ = ocl::Tensor();
  left_ = pooled(q, left4_);
  right_ = pooled(q, right4_);
}

ocl::Tensor TFCL::aligned(ocl::Queue& q, int t0, int n, bool fromPrevious) const {
  const int frames = static_cast<int>(right4_.dim(0));
  ocl::Tensor a(*q.runtime, {n, right4_.dim(1), right4_.dim(2), right4_.dim(3)});
  if (fromPrevious) {
    const int first = std::max(t0, 1), m = t0 + n - first;
    if (t0 == 0) ops::copy(q, right4_.items(0, 1), a.items(0, 1));
    if (m > 0) ops::warp(q, right4_.items(first - 1, m), forward4_.items(first - 1, m), a.items(first - t0, m));
  } else {
    const int m = std::min(t0 + n, frames - 1) - t0;
    if (m > 0) ops::warp(q, right4_.items(t0 + 1, m), backward4_.items(t0, m), a.items(0, m));
    if (t0 + n == frames) ops::copy(q, right4_.items(frames - 1, 1), a.items(n - 1, 1));
  }
  return pooled(q, a);
}

void TFCL::forward(ocl::Queue& q, const ocl::Tensor& disp, int t0, const ocl::Tensor& out,
                   ops::CorrWindow window) const {
  const int n = static_cast<int>(out.dim(0));
  const ocl::Tensor left = left_.items(t0, n);
  ops::warpLocalCorrelation(q, left, right_.items(t0, n), disp, out.channels(0, 9), window);
  ops::warpLocalCorrelation(q, left, aligned(q, t0, n, true), disp, out.channels(9, 9), window);
  ops::warpLocalCorrelation(q, left, aligned(q, t0, n, false), disp, out.channels(18, 9), window);
}

}  // namespace bidacl::net
