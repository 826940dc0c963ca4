#include "net/searaft/conv_head.h"

#include "net/conv_params.h"

namespace bidacl::net {
namespace {

ops::Conv2d scaledConv(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int kernel, float scale) {
  ConvParams p = convParams(scope, in, out, kernel, kernel);
  if (scale != 1.f) p.scaleOutputs(scale);
  return ops::Conv2d(rt, p.weight, p.bias);
}

}  // namespace

ConvHead::ConvHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int out, int secondKernel,
                   float outputScale)
    : hidden_(hidden),
      first_(loadConv2d(rt, scope.sub("0"), in, hidden, 3)),
      second_(scaledConv(rt, scope.sub("2"), hidden, out, secondKernel, outputScale)) {}

::cl::Event ConvHead::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const {
  ocl::Tensor h(x.runtime(), {x.dim(0), hidden_, x.dim(2), x.dim(3)});
  first_.forward(q, x, h, ops::Act::ReLU);
  return second_.forward(q, h, out);
}

}  // namespace bidacl::net
