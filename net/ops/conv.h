#pragma once
#include <optional>

#include "cl/runtime.h"
#include "net/ops/activation.h"
#include "net/ops/conv_core.h"
#include "net/ops/conv_plan.h"
#include "net/reference/host_tensor.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

struct Conv2dOptions {
  int sh = 1, sw = 1;
  int ph = -1, pw = -1;  // −1: k//2, what every network conv uses
  int groups = 1;
  std::optional<ConvPlan> plan;  // forces a path and blocking (tests, benchmarks)
  Conv2dOptions& stride(int s) { return stride(s, s); }
  Conv2dOptions& stride(int h, int w) { sh = h; sw = w; return *this; }
  Conv2dOptions& padding(int h, int w) { ph = h; pw = w; return *this; }
  Conv2dOptions& grouped(int g) { groups = g; return *this; }
  Conv2dOptions& forcePlan(ConvPlan p) { plan = p; return *this; }
};

// What Conv2d and Conv3d share: a convolution over (t, h, w), 2-D ones with t of size 1,
// folded onto the kernels' geometry (ConvCore). At stride 1, kernels (1,kh,kw) run as
// 2-D convs over the N·T images, (kt,1,1) as a (kt,1) conv over each channel's
// T×(H·W) plane, 1×1(×1) ones over one image of all pixels per channel, others (3×3×3)
// over t as well; strided ones (IGEV's hourglass: 3×3×3 stride 2) always over t, h
// and w.
class ConvLayer {
 public:
  ocl::Shape outputShape(const ocl::Shape& input) const;
  // The path and blocking a forward on this input shape uses.
  ConvPlan plan(const ocl::Shape& input) const;
  ::cl::Event forward(Queue& q, const Tensor& x, const Tensor& out, Act act = Act::None,
                      const Tensor* residual = nullptr, const Events& wait = {}) const;
  // forward, and other.forward(x.channels(c0, …), otherOut, otherAct, otherResidual): a
  // second layer of the same kernel, stride and padding over the input's last channels.
  // Where both take the Winograd path and this one its staged passes, the second
  // multiplies this layer's transformed input instead of transforming those channels
  // again (winograd::Companion).
  ::cl::Event forwardBeside(Queue& q, const Tensor& x, const Tensor& out, Act act, const Tensor* residual,
                            const ConvLayer& other, int c0, const Tensor& otherOut, Act otherAct,
                            const Tensor* otherResidual, const Events& wait = {}) const;

  int inChannels() const { return in_; }
  int outChannels() const { return out_; }

 protected:
  // Kernel size, stride and padding over (t, h, w); padding −1 is k//2.
  struct Dims {
    int k[3], s[3], p[3];
  };
  // weight (O, C/groups, k…) of the tensors' rank (4: Conv2d, 5: Conv3d), bias (O) or empty.
  ConvLayer(ocl::Runtime& rt, const char* op, int rank, const ref::HostTensor& weight, const ref::HostTensor& bias,
            Dims d, int groups, std::optional<ConvPlan> plan);

 private:
  enum class Fold { Flat, Images, TimePlane };
  struct Setup {
    const char* op;
    int rank;
    Dims d;
    Fold fold;
    ConvGeometry g;
  };
  struct Folded {
    ConvImages x, out;
  };
  static Setup setup(const char* op, const ref::HostTensor& weight, Dims d, int groups);
  ConvLayer(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Setup s,
            std::optional<ConvPlan> plan);
  Folded fold(const ocl::Shape& in, const Tensor* x, const Tensor* out) const;
  int in_, out_;
  Setup s_;
  ConvCore core_;
};

// A 2-D convolution layer on NCHW tensors with its weights on the device.
//   out = act(conv(x) + bias + residual)
// which covers RAFT's residual blocks (ReLU(skip + y): residual before the activation)
// and ResidualBlockNoBN (x + conv2(…): act None). x, out and residual may be channel
// views (batch stride above C·H·W), so concats are written and slices read in place;
// residual may be out itself; x must not share elements with out.
// A Linear(in, out) on channels (NHWC in PyTorch, e.g. SEA-RAFT's pwconv) is this conv
// with kernel 1×1: fromLinear takes the (out, in) weight as it is.
class Conv2d : public ConvLayer {
 public:
  // weight (O, C/groups, kh, kw), bias (O) or empty: PyTorch layout.
  Conv2d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias = {},
         Conv2dOptions opt = {});
  static Conv2d fromLinear(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias = {},
                           std::optional<ConvPlan> plan = std::nullopt);
};

struct Conv3dOptions {
  int st = 1, sh = 1, sw = 1;
  int pt = -1, ph = -1, pw = -1;  // −1: k//2
  std::optional<ConvPlan> plan;
  Conv3dOptions& stride(int s) { st = sh = sw = s; return *this; }
  Conv3dOptions& padding(int t, int h, int w) { pt = t; ph = h; pw = w; return *this; }
  Conv3dOptions& forcePlan(ConvPlan p) { plan = p; return *this; }
};

// A 3-D convolution on N,C,T,H,W tensors, with the same epilogue and views as Conv2d.
class Conv3d : public ConvLayer {
 public:
  // weight (O, C, kt, kh, kw), bias (O) or empty.
  Conv3d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias = {},
         Conv3dOptions opt = {});
};

}  // namespace bidacl::ops
