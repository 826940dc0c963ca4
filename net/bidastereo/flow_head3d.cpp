#include "net/bidastereo/flow_head3d.h"

namespace bidacl::net {
namespace {
ops::Conv3d conv(ocl::Runtime& rt, const ParamScope& s, int out, int in) {
  return ops::Conv3d(rt, s.get("weight", {out, in, 3, 3, 3}), s.get("bias", {out}));
}
}  // namespace

FlowHead3D::FlowHead3D(ocl::Runtime& rt, const ParamScope& scope)
    : conv1_(conv(rt, scope.sub("conv1"), 256, 128)), conv2_(conv(rt, scope.sub("conv2"), 2, 256)) {}

void FlowHead3D::forward(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& hidden,
                         const ocl::Tensor& delta) const {
  conv1_.forward(q, net, hidden, ops::Act::ReLU);
  conv2_.forward(q, hidden, delta);
}

}  // namespace bidacl::net
