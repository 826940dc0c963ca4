#include "net/searaft/conv_next_block.h"

#include "net/conv_params.h"
#include "net/ops/norm.h"

namespace bidacl::net {
namespace {

ocl::Tensor uploaded(ocl::Runtime& rt, const ref::HostTensor& t) {
  ocl::Tensor d(rt, t.shape);
  d.upload(rt.queue(0), t.data);
  return d;
}

// pwconv2 with the layer scale gamma folded in: gamma·(W·h + b) = (gamma·W)·h + gamma·b.
ops::Conv2d scaledLinear(ocl::Runtime& rt, const ParamScope& scope, int in, int out, const ref::HostTensor& gamma) {
  ConvParams p{scope.get("weight", {out, in}), scope.get("bias", {out})};
  p.scaleOutputs(gamma.data);
  return ops::Conv2d::fromLinear(rt, p.weight, p.bias);
}

}  // namespace

ConvNextBlock::ConvNextBlock(ocl::Runtime& rt, const ParamScope& scope, int dim, int outputDim)
    : dim_(dim),
      hidden_(4 * outputDim),
      dwconv_(loadConv2d(rt, scope.sub("dwconv"), dim, dim, 7, ops::Conv2dOptions().grouped(dim))),
      normWeight_(uploaded(rt, scope.sub("norm").get("weight", {dim}))),
      normBias_(uploaded(rt, scope.sub("norm").get("bias", {dim}))),
      pwconv1_(ops::Conv2d::fromLinear(rt, scope.sub("pwconv1").get("weight", {hidden_, dim}),
                                       scope.sub("pwconv1").get("bias", {hidden_}))),
      pwconv2_(scaledLinear(rt, scope.sub("pwconv2"), hidden_, dim, scope.get("gamma", {dim}))),
      final_(loadConv2d(rt, scope.sub("final"), dim, outputDim, 1)) {}

::cl::Event ConvNextBlock::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const {
  ocl::Runtime& rt = x.runtime();
  const int64_t n = x.dim(0), h = x.dim(2), w = x.dim(3);
  ocl::Tensor u(rt, {n, dim_, h, w}), hidden(rt, {n, hidden_, h, w});
  dwconv_.forward(q, x, u);
  ops::layerNormChannels(q, u, normWeight_, normBias_, u);
  pwconv1_.forward(q, u, hidden, ops::Act::GELU);
  pwconv2_.forward(q, hidden, u, ops::Act::None, &x);  // v = x + gamma·pwconv2(…), over u
  return final_.forward(q, u, out);
}

}  // namespace bidacl::net
