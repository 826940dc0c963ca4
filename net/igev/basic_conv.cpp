#include "net/igev/basic_conv.h"

#include <cmath>

#include "net/ops/conv_batchnorm.h"
#include "net/ops/norm.h"

namespace bidacl::net::igev {
namespace {

ocl::Shape kernelShape(int dims, int64_t a, int64_t b, int64_t k) {
  ocl::Shape s = {a, b};
  for (int i = 0; i < dims; ++i) s.push_back(k);
  return s;
}

struct Weights {
  ref::HostTensor weight, bias;
};

// The conv's weight with the eval-mode BatchNorm folded in (when there is one). A
// transposed conv's output channels are its weight's dimension 1.
Weights load(const ParamScope& scope, const BasicConvConfig& c) {
  const int k = c.deconv ? 4 : c.kernel;
  Weights w;
  w.weight = scope.sub("conv").get("weight", c.deconv ? kernelShape(c.dims, c.in, c.out, k)
                                                      : kernelShape(c.dims, c.out, c.in, k));
  if (c.norm == BlockNorm::Instance) return w;
  const ParamScope bn = scope.sub("bn");
  const ocl::Shape per = {c.out};
  if (c.norm == BlockNorm::UnusedBatch) {
    for (const char* name : {"weight", "bias", "running_mean", "running_var"}) bn.expectUnused(name, per);
    bn.expectUnused("num_batches_tracked");
    return w;
  }
  const auto gamma = bn.get("weight", per), beta = bn.get("bias", per), mean = bn.get("running_mean", per),
             var = bn.get("running_var", per);
  bn.expectUnused("num_batches_tracked");
  if (!c.deconv) {
    const ops::FoldedConv f = ops::foldBatchNorm(w.weight, {}, gamma, beta, mean, var);
    return {f.weight, f.bias};
  }
  const int64_t inner = w.weight.count() / (int64_t(c.in) * c.out);
  w.bias = ref::HostTensor({c.out});
  for (int o = 0; o < c.out; ++o) {
    const double s = gamma.at(o) / std::sqrt(double(var.at(o)) + 1e-5);
    w.bias.at(o) = static_cast<float>(beta.at(o) - mean.at(o) * s);
    for (int i = 0; i < c.in; ++i)
      for (int64_t j = 0; j < inner; ++j) {
        float& v = w.weight.at((int64_t(i) * c.out + o) * inner + j);
        v = static_cast<float>(v * s);
      }
  }
  return w;
}
}  // namespace

BasicConv::BasicConv(ocl::Runtime& rt, const ParamScope& scope, const BasicConvConfig& config) : config_(config) {
  const Weights w = load(scope, config);
  if (config.deconv) {
    deconv_.emplace(rt, w.weight, w.bias);
  } else if (config.dims == 3) {
    conv3d_.emplace(rt, w.weight, w.bias, ops::Conv3dOptions{}.stride(config.stride));
  } else {
    conv2d_.emplace(rt, w.weight, w.bias, ops::Conv2dOptions{}.stride(config.stride));
  }
}

ops::Act BasicConv::act() const { return config_.relu ? ops::Act::LeakyReLU001 : ops::Act::None; }

ocl::Shape BasicConv::outputShape(const ocl::Shape& input) const {
  if (deconv_) return deconv_->outputShape(input);
  return conv3d_ ? conv3d_->outputShape(input) : conv2d_->outputShape(input);
}

void BasicConv::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const {
  // Instance norm needs the whole conv output first, so its activation follows it.
  const bool instance = config_.norm == BlockNorm::Instance;
  const ops::Act fused = instance ? ops::Act::None : act();
  if (deconv_)
    deconv_->forward(q, x, out, fused);
  else if (conv3d_)
    conv3d_->forward(q, x, out, fused);
  else
    conv2d_->forward(q, x, out, fused);
  if (instance) ops::instanceNorm(q, out, out, act());
}

ocl::Tensor BasicConv::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  ocl::Tensor out(*q.runtime, outputShape(x.shape()));
  forward(q, x, out);
  return out;
}

}  // namespace bidacl::net::igev
