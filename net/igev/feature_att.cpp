#include "net/igev/feature_att.h"

#include "net/ops/cost_volume.h"

namespace bidacl::net::igev {
namespace {
ops::Conv2d attention(ocl::Runtime& rt, const ParamScope& scope, int in, int out) {
  return ops::Conv2d(rt, scope.get("weight", {out, in, 1, 1}), scope.get("bias", {out}));
}
}  // namespace

FeatureAtt::FeatureAtt(ocl::Runtime& rt, const ParamScope& scope, int costChannels, int featureChannels)
    : reduce_(rt, scope.sub("feat_att.0"),
              {featureChannels, featureChannels / 2, 2, false, 1, 1, BlockNorm::Batch, true}),
      att_(attention(rt, scope.sub("feat_att.1"), featureChannels / 2, costChannels)) {}

void FeatureAtt::apply(ocl::Queue& q, const ocl::Tensor& cost, const ocl::Tensor& feature) const {
  const ocl::Tensor mid = reduce_.forward(q, feature);
  ocl::Tensor att(*q.runtime, att_.outputShape(mid.shape()));
  att_.forward(q, mid, att, ops::Act::Sigmoid);
  ops::scaleFrames(q, cost, att, cost);
}

}  // namespace bidacl::net::igev
