#pragma once
#include "net/igev/basic_conv.h"

namespace bidacl::net::igev {

// IGEV's FeatureAtt(cv_chan, feat_chan): `feat_att.0` BasicConv 1×1 feat→feat/2 (BN,
// LeakyReLU), `feat_att.1` Conv 1×1 feat/2→cv with bias; the cost volume is multiplied by
// sigmoid of that map, broadcast over the disparities.
class FeatureAtt {
 public:
  FeatureAtt(ocl::Runtime& rt, const ParamScope& scope, int costChannels, int featureChannels);
  // cost (1, costChannels, D, h, w), in place (it may be a channel view); feature
  // (1, featureChannels, h, w).
  void apply(ocl::Queue& q, const ocl::Tensor& cost, const ocl::Tensor& feature) const;

 private:
  BasicConv reduce_;
  ops::Conv2d att_;
};

}  // namespace bidacl::net::igev
