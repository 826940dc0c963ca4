#include "net/raft_family/motion_encoder.h"

#include <stdexcept>

#include "net/conv_params.h"
#include "net/ops/elementwise.h"

namespace bidacl::net {

BasicMotionEncoder::BasicMotionEncoder(ocl::Runtime& rt, const ParamScope& s, const MotionEncoderDims& d)
    : dims_(d),
      convc1_(loadConv2d(rt, s.sub("convc1"), d.corr, d.c1, 1)),
      convc2_(loadConv2d(rt, s.sub("convc2"), d.c1, d.c2, 3)),
      convf1_(loadConv2d(rt, s.sub("convf1"), 2, d.f1, 7)),
      convf2_(loadConv2d(rt, s.sub("convf2"), d.f1, d.f2, 3)),
      conv_(loadConv2d(rt, s.sub("conv"), d.c2 + d.f2, 126, 3)) {}

::cl::Event BasicMotionEncoder::forward(ocl::Queue& q, const ocl::Tensor& corr, const ocl::Tensor& flow,
                                        const ocl::Tensor& motion, const ocl::Events& wait) const {
  if (corr.rank() != 4 || corr.dim(1) != dims_.corr || flow.rank() != 4 || flow.dim(1) != 2 || motion.rank() != 4 ||
      motion.dim(1) != 128)
    throw std::invalid_argument("BasicMotionEncoder: expected corr (N," + std::to_string(dims_.corr) +
                                ",h,w), flow (N,2,h,w), motion (N,128,h,w); got " + ocl::shapeString(corr.shape()) +
                                ", " + ocl::shapeString(flow.shape()) + ", " + ocl::shapeString(motion.shape()));
  ocl::Runtime& rt = corr.runtime();
  const int64_t n = corr.dim(0), h = corr.dim(2), w = corr.dim(3);
  ocl::Tensor c1(rt, {n, dims_.c1, h, w}), f1(rt, {n, dims_.f1, h, w});
  ocl::Tensor corFlo(rt, {n, dims_.c2 + dims_.f2, h, w});
  convc1_.forward(q, corr, c1, ops::Act::ReLU, nullptr, wait);
  convc2_.forward(q, c1, corFlo.channels(0, dims_.c2), ops::Act::ReLU);
  convf1_.forward(q, flow, f1, ops::Act::ReLU, nullptr, wait);
  convf2_.forward(q, f1, corFlo.channels(dims_.c2, dims_.f2), ops::Act::ReLU);
  conv_.forward(q, corFlo, motion.channels(0, 126), ops::Act::ReLU);
  return ops::copy(q, flow, motion.channels(126, 2));
}

}  // namespace bidacl::net
