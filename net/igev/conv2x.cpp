#include "net/igev/conv2x.h"

#include <stdexcept>

#include "net/ops/elementwise.h"

namespace bidacl::net::igev {

Conv2x::Conv2x(ocl::Runtime& rt, const ParamScope& scope, int in, int out, BlockNorm norm)
    : out_(out),
      conv1_(rt, scope.sub("conv1"), {in, out, 2, true, 4, 2, norm, true}),
      conv2_(rt, scope.sub("conv2"), {2 * out, 2 * out, 2, false, 3, 1, norm, true}) {}

ocl::Tensor Conv2x::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& skip) const {
  const ocl::Shape up = conv1_.outputShape(x.shape());
  if (skip.rank() != 4 || skip.dim(0) != up[0] || skip.dim(1) != out_ || skip.dim(2) != up[2] ||
      skip.dim(3) != up[3])
    throw std::invalid_argument("igev Conv2x: skip " + ocl::shapeString(skip.shape()) + " does not match the " +
                                "up-sampled " + ocl::shapeString(up) + " (inputs must be divisible by 32)");
  ocl::Tensor cat(*q.runtime, {up[0], 2 * out_, up[2], up[3]});
  conv1_.forward(q, x, cat.channels(0, out_));
  ops::copy(q, skip, cat.channels(out_, out_));
  return conv2_.forward(q, cat);
}

}  // namespace bidacl::net::igev
