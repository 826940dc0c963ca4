#include "net/conv_params.h"

#include <stdexcept>
#include <string>

namespace bidacl::net {

ConvParams& ConvParams::scaleOutputs(const std::vector<float>& factor) {
  const int64_t out = weight.dim(0), per = weight.count() / out;
  if (factor.size() != 1 && static_cast<int64_t>(factor.size()) != out)
    throw std::invalid_argument("ConvParams::scaleOutputs: " + std::to_string(factor.size()) +
                                " factors for " + std::to_string(out) + " output channels");
  for (int64_t o = 0; o < out; ++o) {
    const float f = factor.size() == 1 ? factor[0] : factor[o];
    for (int64_t k = 0; k < per; ++k) weight.at(o * per + k) *= f;
    if (!bias.data.empty()) bias.at(o) *= f;
  }
  return *this;
}

ConvParams convParams(const ParamScope& scope, int in, int out, int kh, int kw, int groups) {
  return {scope.get("weight", {out, in / groups, kh, kw}), scope.get("bias", {out})};
}

ops::Conv2d loadConv2d(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int kernel,
                       ops::Conv2dOptions opt) {
  const ConvParams p = convParams(scope, in, out, kernel, kernel, opt.groups);
  return ops::Conv2d(rt, p.weight, p.bias, opt);
}

}  // namespace bidacl::net
