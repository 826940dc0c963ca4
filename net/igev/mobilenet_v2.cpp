#include "net/igev/mobilenet_v2.h"

#include "net/ops/conv_batchnorm.h"

namespace bidacl::net::igev {
namespace {

// A bias-free conv `<conv>.weight` with BatchNorm `<bn>` folded in.
ops::Conv2d convBn(ocl::Runtime& rt, const ParamScope& scope, const std::string& conv, const std::string& bn,
                   int in, int out, int kernel, int stride, int groups) {
  const auto w = scope.sub(conv).get("weight", {out, in / groups, kernel, kernel});
  const ParamScope n = scope.sub(bn);
  const ocl::Shape per = {out};
  const auto gamma = n.get("weight", per), beta = n.get("bias", per), mean = n.get("running_mean", per),
             var = n.get("running_var", per);
  n.expectUnused("num_batches_tracked");
  const ops::FoldedConv f = ops::foldBatchNorm(w, {}, gamma, beta, mean, var);
  return ops::Conv2d(rt, f.weight, f.bias, ops::Conv2dOptions{}.stride(stride).grouped(groups));
}
}  // namespace

DepthwiseSeparable::DepthwiseSeparable(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride)
    : residual_(stride == 1 && in == out),
      convDw_(convBn(rt, scope, "conv_dw", "bn1", in, in, 3, stride, in)),
      convPw_(convBn(rt, scope, "conv_pw", "bn2", in, out, 1, 1, 1)) {}

ocl::Tensor DepthwiseSeparable::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  ocl::Tensor mid(*q.runtime, convDw_.outputShape(x.shape())), out(*q.runtime, convPw_.outputShape(mid.shape()));
  convDw_.forward(q, x, mid, ops::Act::ReLU6);
  convPw_.forward(q, mid, out, ops::Act::None, residual_ ? &x : nullptr);
  return out;
}

InvertedResidual::InvertedResidual(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride,
                                   int expansion)
    : residual_(stride == 1 && in == out),
      convPw_(convBn(rt, scope, "conv_pw", "bn1", in, in * expansion, 1, 1, 1)),
      convDw_(convBn(rt, scope, "conv_dw", "bn2", in * expansion, in * expansion, 3, stride, in * expansion)),
      convPwl_(convBn(rt, scope, "conv_pwl", "bn3", in * expansion, out, 1, 1, 1)) {}

ocl::Tensor InvertedResidual::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  ocl::Tensor wide(*q.runtime, convPw_.outputShape(x.shape()));
  convPw_.forward(q, x, wide, ops::Act::ReLU6);
  ocl::Tensor dw(*q.runtime, convDw_.outputShape(wide.shape()));
  convDw_.forward(q, wide, dw, ops::Act::ReLU6);
  ocl::Tensor out(*q.runtime, convPwl_.outputShape(dw.shape()));
  convPwl_.forward(q, dw, out, ops::Act::None, residual_ ? &x : nullptr);
  return out;
}

MobileNetStage::MobileNetStage(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, int count,
                               bool depthwiseSeparable) {
  if (depthwiseSeparable) {
    ds_.emplace(rt, scope.sub("0"), in, out, stride);
    return;
  }
  for (int i = 0; i < count; ++i)
    blocks_.emplace_back(rt, scope.sub(std::to_string(i)), i == 0 ? in : out, out, i == 0 ? stride : 1, 6);
}

ocl::Tensor MobileNetStage::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  if (ds_) return ds_->forward(q, x);
  ocl::Tensor y = x;
  for (const auto& b : blocks_) y = b.forward(q, y);
  return y;
}

}  // namespace bidacl::net::igev
