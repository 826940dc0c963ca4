#include "net/raft_family/residual_block.h"

#include "net/ops/elementwise.h"

namespace bidacl::net {

namespace {
std::optional<ConvNorm> downsample(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride,
                                   NormKind norm, const std::string& normPrefix, Skip skip) {
  if (skip == Skip::Projection && stride == 1 && in == out) return std::nullopt;
  return ConvNorm(rt, scope.sub("downsample.0"), scope.aliased({normPrefix + "3", "downsample.1"}), norm, in, out, 1,
                  stride);
}
}  // namespace

ResidualBlock::ResidualBlock(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, NormKind norm,
                             const std::string& normPrefix, Skip skip)
    : conv1_(rt, scope.sub("conv1"), scope.sub(normPrefix + "1"), norm, in, out, 3, stride),
      conv2_(rt, scope.sub("conv2"), scope.sub(normPrefix + "2"), norm, out, out, 3, 1),
      downsample_(downsample(rt, scope, in, out, stride, norm, normPrefix, skip)) {}

ocl::Tensor ResidualBlock::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  const ocl::Tensor y = conv2_.forward(q, conv1_.forward(q, x, ops::Act::ReLU), ops::Act::ReLU);
  const ocl::Tensor skip = downsample_ ? downsample_->forward(q, x, ops::Act::None) : x;
  ops::axpby(q, skip, y, y, 1.f, 1.f, ops::Act::ReLU);
  return y;
}

ResidualLayer::ResidualLayer(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, NormKind norm,
                             const std::string& normPrefix, Skip skip)
    : first_(rt, scope.sub("0"), in, out, stride, norm, normPrefix, skip),
      second_(rt, scope.sub("1"), out, out, 1, norm, normPrefix, skip) {}

ocl::Tensor ResidualLayer::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  return second_.forward(q, first_.forward(q, x));
}

}  // namespace bidacl::net
