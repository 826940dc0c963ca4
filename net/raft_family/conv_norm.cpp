#include "net/raft_family/conv_norm.h"

#include "net/ops/conv_batchnorm.h"
#include "net/ops/norm.h"

namespace bidacl::net {

ops::Conv2d ConvNorm::build(ocl::Runtime& rt, const ParamScope& conv, const ParamScope& norm, NormKind kind, int in,
                            int out, int kernel, int stride, ocl::Tensor& gamma, ocl::Tensor& beta) {
  ref::HostTensor weight = conv.get("weight", {out, in, kernel, kernel});
  ref::HostTensor bias = conv.get("bias", {out});
  if (kind == NormKind::BatchEval) {
    const ref::HostTensor g = norm.get("weight", {out}), b = norm.get("bias", {out});
    const ref::HostTensor mean = norm.get("running_mean", {out}), var = norm.get("running_var", {out});
    norm.expectUnused("num_batches_tracked");
    ops::FoldedConv folded = ops::foldBatchNorm(weight, bias, g, b, mean, var);
    weight = std::move(folded.weight);
    bias = std::move(folded.bias);
  } else if (kind == NormKind::BatchStatistics) {
    const ref::HostTensor g = norm.get("weight", {out}), b = norm.get("bias", {out});
    norm.expectUnused("running_mean", {out});
    norm.expectUnused("running_var", {out});
    norm.expectUnused("num_batches_tracked");
    gamma = ocl::Tensor(rt, {out});
    beta = ocl::Tensor(rt, {out});
    gamma.upload(rt.queue(0), g.data);
    beta.upload(rt.queue(0), b.data);
  }
  return ops::Conv2d(rt, weight, bias, ops::Conv2dOptions().stride(stride));
}

ConvNorm::ConvNorm(ocl::Runtime& rt, const ParamScope& conv, const ParamScope& norm, NormKind kind, int in, int out,
                   int kernel, int stride)
    : kind_(kind), conv_(build(rt, conv, norm, kind, in, out, kernel, stride, gamma_, beta_)) {}

::cl::Event ConvNorm::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out, ops::Act act,
                              const ocl::Events& wait) const {
  switch (kind_) {
    case NormKind::Instance:
      conv_.forward(q, x, out, ops::Act::None, nullptr, wait);
      return ops::instanceNorm(q, out, out, act);
    case NormKind::BatchStatistics:
      conv_.forward(q, x, out, ops::Act::None, nullptr, wait);
      return ops::batchNormBatchStats(q, out, gamma_, beta_, out, act);
    case NormKind::None:
    case NormKind::BatchEval:
      break;
  }
  return conv_.forward(q, x, out, act, nullptr, wait);
}

ocl::Tensor ConvNorm::forward(ocl::Queue& q, const ocl::Tensor& x, ops::Act act) const {
  ocl::Tensor out(x.runtime(), outputShape(x.shape()));
  forward(q, x, out, act);
  return out;
}

}  // namespace bidacl::net
