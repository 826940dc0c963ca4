#include "net/raft_family/basic_encoder.h"

namespace bidacl::net {

BasicEncoder::BasicEncoder(ocl::Runtime& rt, const ParamScope& scope, const BasicEncoderConfig& c)
    : conv1_(rt, scope.sub("conv1"), scope.sub("norm1"), c.norm, 3, 64, 7, c.stemStride),
      layer1_(rt, scope.sub("layer1"), 64, 64, 1, c.norm, "norm", c.skip),
      layer2_(rt, scope.sub("layer2"), 64, 96, 2, c.norm, "norm", c.skip),
      layer3_(rt, scope.sub("layer3"), 96, 128, c.layer3Stride, c.norm, "norm", c.skip),
      conv2_(rt, scope.sub("conv2").get("weight", {c.outputDim, 128, 1, 1}), scope.sub("conv2").get("bias", {c.outputDim})) {}

ocl::Tensor BasicEncoder::forward(ocl::Queue& q, const ocl::Tensor& images) const {
  const ocl::Tensor x = layer3_.forward(q, layer2_.forward(q, layer1_.forward(q, conv1_.forward(q, images, ops::Act::ReLU))));
  ocl::Tensor out(images.runtime(), conv2_.outputShape(x.shape()));
  conv2_.forward(q, x, out);
  return out;
}

}  // namespace bidacl::net
