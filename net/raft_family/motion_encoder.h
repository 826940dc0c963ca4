#pragma once
#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// Channel counts of a BasicMotionEncoder: RAFT and SEA-RAFT {324, 256, 192, 128, 64},
// RAFT-Stereo {36, 64, 64, 64, 64}; `conv` always makes 126 so that with the flow the
// motion features are 128 channels.
struct MotionEncoderDims {
  int corr, c1, c2, f1, f2;
};

// RAFT's BasicMotionEncoder (third_party/RAFT/core/update.py): cor = ReLU(convc2 3×3(ReLU(convc1 1×1(corr)))),
// flo = ReLU(convf2 3×3(ReLU(convf1 7×7(flow)))), out = ReLU(conv 3×3(concat(cor, flo))),
// motion = concat(out, flow).
class BasicMotionEncoder {
 public:
  BasicMotionEncoder(ocl::Runtime& rt, const ParamScope& scope, const MotionEncoderDims& dims);
  // corr (N,dims.corr,h,w), flow (N,2,h,w) in low-resolution pixels; motion: a (N,128,h,w)
  // tensor or channel view (e.g. the motion part of a GRU's input, written in place).
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& corr, const ocl::Tensor& flow, const ocl::Tensor& motion,
                      const ocl::Events& wait = {}) const;

 private:
  MotionEncoderDims dims_;
  ops::Conv2d convc1_, convc2_, convf1_, convf2_, conv_;
};

}  // namespace bidacl::net
