#include "net/raft_family/multi_basic_encoder.h"

namespace bidacl::net {

MultiBasicEncoder::Heads MultiBasicEncoder::heads(ocl::Runtime& rt, const ParamScope& scope, NormKind norm,
                                                  bool withBlock) {
  auto one = [&](const ParamScope& s) {
    const ParamScope conv = withBlock ? s.sub("1") : s;
    std::optional<ResidualBlock> block;
    if (withBlock) block.emplace(rt, s.sub("0"), 128, 128, 1, norm);
    return Head{std::move(block), ops::Conv2d(rt, conv.get("weight", {128, 128, 3, 3}), conv.get("bias", {128}))};
  };
  return {one(scope.sub("0")), one(scope.sub("1"))};
}

namespace {
const char* headName(MultiEncoderLayout layout, int level) {
  static const char* raftStereo[] = {"outputs08", "outputs16", "outputs32"};
  static const char* igev[] = {"outputs04", "outputs08", "outputs16"};
  return (layout == MultiEncoderLayout::RaftStereo ? raftStereo : igev)[level];
}
}  // namespace

MultiBasicEncoder::MultiBasicEncoder(ocl::Runtime& rt, const ParamScope& s, MultiEncoderLayout layout, NormKind norm)
    : conv1_(rt, s.sub("conv1"), s.sub("norm1"), norm, 3, 64, 7, 1),
      layer1_(rt, s.sub("layer1"), 64, 64, 1, norm),
      layer2_(rt, s.sub("layer2"), 64, 96, 2, norm),
      layer3_(rt, s.sub("layer3"), 96, 128, 2, norm),
      layer4_(rt, s.sub("layer4"), 128, 128, 2, norm),
      layer5_(rt, s.sub("layer5"), 128, 128, 2, norm),
      out04_(heads(rt, s.sub(headName(layout, 0)), norm, true)),
      out08_(heads(rt, s.sub(headName(layout, 1)), norm, true)),
      out16_(heads(rt, s.sub(headName(layout, 2)), norm, false)) {}

ocl::Tensor MultiBasicEncoder::Head::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  const ocl::Tensor in = block ? block->forward(q, x) : x;
  ocl::Tensor out(x.runtime(), conv.outputShape(in.shape()));
  conv.forward(q, in, out);
  return out;
}

std::array<ocl::Tensor, 2> MultiBasicEncoder::apply(ocl::Queue& q, const Heads& h, const ocl::Tensor& x) {
  return {h[0].forward(q, x), h[1].forward(q, x)};
}

std::array<std::array<ocl::Tensor, 2>, 3> MultiBasicEncoder::forward(ocl::Queue& q, const ocl::Tensor& image) const {
  const ocl::Tensor x04 =
      layer3_.forward(q, layer2_.forward(q, layer1_.forward(q, conv1_.forward(q, image, ops::Act::ReLU))));
  const ocl::Tensor x08 = layer4_.forward(q, x04);
  const ocl::Tensor x16 = layer5_.forward(q, x08);
  return {apply(q, out04_, x04), apply(q, out08_, x08), apply(q, out16_, x16)};
}

}  // namespace bidacl::net
