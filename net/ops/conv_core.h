#pragma once
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "net/ops/activation.h"
#include "net/ops/conv_plan.h"

namespace bidacl::ops {

// A tensor as the convolution kernels see it: n items of t images of c channels of
// h×w pixels; item i starts at i·ns, channel c at c·cs, image t at t·ts (elements,
// from the tensor's offset). Conv2d and Conv3d fold their tensors onto this, e.g. a
// 1×1 conv sees one image of H·W pixels per channel, a (k,1,1) 3-D conv a (k,1) conv
// over the T×(H·W) plane of each channel. Passed by value as common.cl's conv_images.
struct ConvImages {
  cl_int n = 1, c = 1, t = 1, h = 1, w = 1;
  cl_int ns = 0, cs = 0, ts = 0;
};

// Kernel, strides and zero padding over (t, h, w) of a folded convolution, and its
// groups: common.cl's conv_geometry.
struct ConvGeometry {
  cl_int kt = 1, kh = 1, kw = 1;
  cl_int st = 1, sh = 1, sw = 1;
  cl_int pt = 0, ph = 0, pw = 0;
  cl_int groups = 1;
  bool operator==(const ConvGeometry& o) const {
    return kt == o.kt && kh == o.kh && kw == o.kw && st == o.st && sh == o.sh && sw == o.sw && pt == o.pt &&
           ph == o.ph && pw == o.pw && groups == o.groups;
  }
};

// One launch of a layer as its CPU paths (Winograd, im2col) see it: the input, the
// packed weights, the padded bias and the output as folded images, and the optional
// residual with its item stride.
struct ConvLaunch {
  const ocl::Tensor& x;
  const ConvImages& xi;
  const ocl::Tensor& weights;
  const ocl::Tensor& bias;
  const ocl::Tensor& out;
  const ConvImages& oi;
  const ocl::Tensor* res;
  int resNs;
};

// The device half of a convolution layer: weights packed for its plan, the bias, and
// the launch over folded images. On a CPU (or with a forced plan) the plan is fixed per
// layer; on a GPU-typed device it is chosen per shape class (conv_tuner.h), and the
// weights are packed for a plan on its first launch.
class ConvCore {
 public:
  // weight: PyTorch layout (O, C/groups, kt, kh, kw) flattened; bias: O values or empty.
  ConvCore(ocl::Runtime& rt, std::string op, int outChannels, int inChannels, ConvGeometry g,
           const std::vector<float>& weight, const std::vector<float>& bias, std::optional<ConvPlan> forced);

  const ConvGeometry& geometry() const { return g_; }
  // The plan a launch from xi to oi uses.
  ConvPlan plan(const ConvImages& xi, const ConvImages& oi) const;
  // out = act(conv(x) + bias + res); res (optional) is laid out like out except for
  // its item stride resNs.
  ::cl::Event run(ocl::Queue& q, const ocl::Tensor& x, const ConvImages& xi, const ocl::Tensor& out,
                  const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs,
                  const ocl::Events& wait) const;
  // What `other` writes beside this layer's run: its output (folded as oi) and epilogue.
  struct Beside {
    const ConvCore& other;
    int c0;  // it reads channels c0 … of this layer's input
    const ocl::Tensor& out;
    const ConvImages& oi;
    Act act;
    const ocl::Tensor* res;
    int resNs;
  };
  // Whether runBeside can run `other` over channels c0 … of a launch from xi to oi from
  // this layer's transformed input: both on the Winograd path, this one staged (not
  // fused), one geometry, outputs of one extent (winograd::Companion).
  bool sharesInput(const ConvCore& other, const ConvImages& xi, const ConvImages& oi, const ConvImages& otherOi) const;
  // run, and b.other's convolution from the same transformed input (sharesInput).
  ::cl::Event runBeside(ocl::Queue& q, const ocl::Tensor& x, const ConvImages& xi, const ocl::Tensor& out,
                        const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs, const Beside& b,
                        const ocl::Events& wait) const;

 private:
  // A GPU's plan for this launch's shape class (conv_tuner.h).
  ConvPlan choose(const ConvImages& xi, const ConvImages& oi, Act act, bool hasRes) const;
  // The weights as plan p reads them: blocked by its ob (direct) or PyTorch's layout.
  const ocl::Tensor& weightsFor(const ConvPlan& p) const;
  ::cl::Event launch(ocl::Queue& q, const ConvPlan& p, const ocl::Tensor& x, const ConvImages& xi,
                     const ocl::Tensor& out, const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs,
                     const ocl::Events& wait) const;
  // Seconds one launch of plan p takes on this shape, on scratch tensors (the tuner's
  // measurement).
  double time(const ConvPlan& p, const ConvImages& xi, const ConvImages& oi, Act act, bool hasRes) const;

  ocl::Runtime* rt_;
  std::string op_;
  int outChannels_, cin_;
  ConvGeometry g_;
  std::optional<ConvPlan> fixed_;  // the layer's one plan, or none: chosen per shape
  ocl::Tensor bias_;
  // The packings made so far, by the direct path's ob (0: PyTorch's layout), and the
  // PyTorch-layout weights they are made from (kept only where plans follow shapes).
  // Shared by copies of the layer.
  struct Packings {
    std::mutex mutex;
    std::vector<float> host;
    std::map<int, ocl::Tensor> device;
  };
  std::shared_ptr<Packings> weights_;
};

// Whether two tensors share any element (views of one buffer may interleave by item).
bool sharesElements(const ocl::Tensor& a, const ocl::Tensor& b);

}  // namespace bidacl::ops

namespace bidacl::ocl {
template <>
struct IsKernelStruct<ops::ConvImages> : std::true_type {};
template <>
struct IsKernelStruct<ops::ConvGeometry> : std::true_type {};
}  // namespace bidacl::ocl
