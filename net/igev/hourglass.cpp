#include "net/igev/hourglass.h"

namespace bidacl::net::igev {
namespace {
BasicConvConfig conv3d(int in, int out, int kernel, int stride) {
  return {in, out, 3, false, kernel, stride, BlockNorm::Batch, true};
}
BasicConvConfig deconv3d(int in, int out, BlockNorm norm, bool relu) { return {in, out, 3, true, 4, 2, norm, relu}; }
}  // namespace

Hourglass::Stage Hourglass::stage(ocl::Runtime& rt, const ParamScope& scope, int in, int out) {
  return {BasicConv(rt, scope.sub("0"), conv3d(in, out, 3, 2)), BasicConv(rt, scope.sub("1"), conv3d(out, out, 3, 1))};
}

Hourglass::Agg Hourglass::agg(ocl::Runtime& rt, const ParamScope& scope, int in, int out) {
  return {BasicConv(rt, scope.sub("0"), conv3d(in, out, 1, 1)), BasicConv(rt, scope.sub("1"), conv3d(out, out, 3, 1)),
          BasicConv(rt, scope.sub("2"), conv3d(out, out, 3, 1))};
}

Hourglass::Hourglass(ocl::Runtime& rt, const ParamScope& scope, int in)
    : in_(in),
      conv1_(stage(rt, scope.sub("conv1"), in, 2 * in)),
      conv2_(stage(rt, scope.sub("conv2"), 2 * in, 4 * in)),
      conv3_(stage(rt, scope.sub("conv3"), 4 * in, 6 * in)),
      conv3Up_(rt, scope.sub("conv3_up"), deconv3d(6 * in, 4 * in, BlockNorm::Batch, true)),
      conv2Up_(rt, scope.sub("conv2_up"), deconv3d(4 * in, 2 * in, BlockNorm::Batch, true)),
      conv1Up_(rt, scope.sub("conv1_up"), deconv3d(2 * in, 8, BlockNorm::UnusedBatch, false)),
      agg0_(agg(rt, scope.sub("agg_0"), 8 * in, 4 * in)),
      agg1_(agg(rt, scope.sub("agg_1"), 4 * in, 2 * in)),
      att8_(rt, scope.sub("feature_att_8"), 2 * in, 64),
      att16_(rt, scope.sub("feature_att_16"), 4 * in, 192),
      att32_(rt, scope.sub("feature_att_32"), 6 * in, 160),
      attUp16_(rt, scope.sub("feature_att_up_16"), 4 * in, 192),
      attUp8_(rt, scope.sub("feature_att_up_8"), 2 * in, 64) {}

ocl::Tensor Hourglass::forward(ocl::Queue& q, const ocl::Tensor& cost, const FeatureMaps& left) const {
  ocl::Runtime& rt = *q.runtime;
  const auto withChannels = [](ocl::Shape s, int64_t c) {
    s[1] = c;
    return s;
  };
  // The skips live in the second half of the concatenations the up path reads.
  const ocl::Shape s1 = conv1_.down.outputShape(cost.shape());
  ocl::Tensor cat1(rt, withChannels(s1, 4 * in_));
  const ocl::Tensor conv1 = cat1.channels(2 * in_, 2 * in_);
  conv1_.same.forward(q, conv1_.down.forward(q, cost), conv1);
  att8_.apply(q, conv1, left.x8);

  const ocl::Shape s2 = conv2_.down.outputShape(s1);
  ocl::Tensor cat2(rt, withChannels(s2, 8 * in_));
  const ocl::Tensor conv2 = cat2.channels(4 * in_, 4 * in_);
  conv2_.same.forward(q, conv2_.down.forward(q, conv1), conv2);
  att16_.apply(q, conv2, left.x16);

  const ocl::Tensor conv3 = conv3_.same.forward(q, conv3_.down.forward(q, conv2));
  att32_.apply(q, conv3, left.x32);

  conv3Up_.forward(q, conv3, cat2.channels(0, 4 * in_));
  const ocl::Tensor agg0 = agg0_.b.forward(q, agg0_.a.forward(q, agg0_.reduce.forward(q, cat2)));
  attUp16_.apply(q, agg0, left.x16);

  conv2Up_.forward(q, agg0, cat1.channels(0, 2 * in_));
  const ocl::Tensor agg1 = agg1_.b.forward(q, agg1_.a.forward(q, agg1_.reduce.forward(q, cat1)));
  attUp8_.apply(q, agg1, left.x8);
  return conv1Up_.forward(q, agg1);
}

}  // namespace bidacl::net::igev
