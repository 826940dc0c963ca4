#include "net/raft_family/flow_head.h"

#include <stdexcept>

namespace bidacl::net {
namespace {

ops::Conv2d headOutput(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int kept) {
  ref::HostTensor w = scope.get("weight", {out, in, 3, 3}), b = scope.get("bias", {out});
  if (kept < 0) kept = out;
  if (kept < 1 || kept > out)
    throw std::invalid_argument("FlowHead: cannot keep " + std::to_string(kept) + " of " + std::to_string(out) +
                                " outputs");
  w.data.resize(static_cast<size_t>(kept) * in * 9);
  w.shape[0] = kept;
  b.data.resize(static_cast<size_t>(kept));
  b.shape[0] = kept;
  return ops::Conv2d(rt, w, b);
}

ref::HostTensor scaled(ref::HostTensor t, float s) {
  for (float& v : t.data) v *= s;
  return t;
}

}  // namespace

FlowHead::FlowHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int out, int kept)
    : conv1_(rt, scope.sub("conv1").get("weight", {hidden, in, 3, 3}), scope.sub("conv1").get("bias", {hidden})),
      conv2_(headOutput(rt, scope.sub("conv2"), hidden, out, kept)) {}

::cl::Event FlowHead::forward(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& out,
                              const ocl::Tensor* residual, const ocl::Events& wait) const {
  ocl::Tensor hidden(*q.runtime, conv1_.outputShape(net.shape()));
  conv1_.forward(q, net, hidden, ops::Act::ReLU, nullptr, wait);
  return conv2_.forward(q, hidden, out, ops::Act::None, residual);
}

MaskHead::MaskHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int rate)
    : conv0_(rt, scope.sub("0").get("weight", {hidden, in, 3, 3}), scope.sub("0").get("bias", {hidden})),
      conv2_(rt, scaled(scope.sub("2").get("weight", {9 * rate * rate, hidden, 1, 1}), 0.25f),
             scaled(scope.sub("2").get("bias", {9 * rate * rate}), 0.25f)) {}

ocl::Tensor MaskHead::forward(ocl::Queue& q, const ocl::Tensor& net) const {
  ocl::Tensor hidden(*q.runtime, conv0_.outputShape(net.shape()));
  conv0_.forward(q, net, hidden, ops::Act::ReLU);
  ocl::Tensor mask(*q.runtime, conv2_.outputShape(hidden.shape()));
  conv2_.forward(q, hidden, mask);
  return mask;
}

}  // namespace bidacl::net
