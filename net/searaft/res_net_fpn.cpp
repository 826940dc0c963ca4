#include "net/searaft/res_net_fpn.h"

#include <stdexcept>

#include "net/conv_params.h"

namespace bidacl::net {

ResNetFPN::ResNetFPN(ocl::Runtime& rt, const ParamScope& scope, int inChannels, NormKind norm)
    : norm_(norm),
      conv1_(rt, scope.sub("conv1"), scope.sub("bn1"), norm, inChannels, 64, 7, 2),
      layer1_(rt, scope.sub("layer1"), 64, 64, 1, norm, "bn"),
      layer2_(rt, scope.sub("layer2"), 64, 128, 2, norm, "bn"),
      layer3_(rt, scope.sub("layer3"), 128, 256, 2, norm, "bn"),
      finalConv_(loadConv2d(rt, scope.sub("final_conv"), 256, 256, 1)) {}

ocl::Tensor ResNetFPN::forward(ocl::Queue& q, const ocl::Tensor& images) const {
  if (norm_ == NormKind::BatchStatistics && images.dim(0) != 1)
    throw std::invalid_argument("ResNetFPN: batch-statistics norm runs on one item per call, got " +
                                ocl::shapeString(images.shape()));
  ocl::Tensor x = conv1_.forward(q, images, ops::Act::ReLU);
  x = layer3_.forward(q, layer2_.forward(q, layer1_.forward(q, x)));
  ocl::Tensor out(x.runtime(), finalConv_.outputShape(x.shape()));
  finalConv_.forward(q, x, out);
  return out;
}

}  // namespace bidacl::net
