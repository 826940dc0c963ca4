#include "net/igev/feature.h"

#include "net/ops/conv_batchnorm.h"

namespace bidacl::net::igev {
namespace {
ops::Conv2d stem(ocl::Runtime& rt, const ParamScope& scope) {
  const auto w = scope.sub("conv_stem").get("weight", {32, 3, 3, 3});
  const ParamScope bn = scope.sub("bn1");
  const auto gamma = bn.get("weight", {32}), beta = bn.get("bias", {32}), mean = bn.get("running_mean", {32}),
             var = bn.get("running_var", {32});
  bn.expectUnused("num_batches_tracked");
  const ops::FoldedConv f = ops::foldBatchNorm(w, {}, gamma, beta, mean, var);
  return ops::Conv2d(rt, f.weight, f.bias, ops::Conv2dOptions{}.stride(2));
}
}  // namespace

Feature::Feature(ocl::Runtime& rt, const ParamScope& scope)
    : convStem_(stem(rt, scope)),
      block0_(rt, scope.sub("block0.0"), 32, 16, 1, 1, true),
      block1_(rt, scope.sub("block1.0"), 16, 24, 2, 2, false),
      block2_(rt, scope.sub("block2.0"), 24, 32, 2, 3, false),
      block3a_(rt, scope.sub("block3.0"), 32, 64, 2, 4, false),
      block3b_(rt, scope.sub("block3.1"), 64, 96, 1, 3, false),
      block4_(rt, scope.sub("block4.0"), 96, 160, 2, 3, false),
      deconv32_16_(rt, scope.sub("deconv32_16"), 160, 96, BlockNorm::Instance),
      deconv16_8_(rt, scope.sub("deconv16_8"), 192, 32, BlockNorm::Instance),
      deconv8_4_(rt, scope.sub("deconv8_4"), 64, 24, BlockNorm::Instance),
      conv4_(rt, scope.sub("conv4"), {48, 48, 2, false, 3, 1, BlockNorm::Instance, true}) {}

FeatureMaps Feature::forward(ocl::Queue& q, const ocl::Tensor& image, Tap tap) const {
  ocl::Tensor x(*q.runtime, convStem_.outputShape(image.shape()));
  convStem_.forward(q, image, x, ops::Act::ReLU6);
  const ocl::Tensor x2 = block0_.forward(q, x);
  const ocl::Tensor x4 = block1_.forward(q, x2);
  const ocl::Tensor x8 = block2_.forward(q, x4);
  const ocl::Tensor x16 = block3b_.forward(q, block3a_.forward(q, x8));
  const ocl::Tensor x32 = block4_.forward(q, x16);
  tap(q, "mnv2_stem", x);
  for (const auto& [b, t] : {std::pair{0, &x2}, {1, &x4}, {2, &x8}, {3, &x16}, {4, &x32}})
    tap(q, "mnv2_block" + std::to_string(b), *t);
  FeatureMaps f;
  f.x32 = x32;
  f.x16 = deconv32_16_.forward(q, x32, x16);
  f.x8 = deconv16_8_.forward(q, f.x16, x8);
  f.x4 = conv4_.forward(q, deconv8_4_.forward(q, f.x8, x4));
  return f;
}

}  // namespace bidacl::net::igev
