#pragma once
// The convolution case both conv case lists declare (the planner's paths, forced ones, the tiled GPU plan).
#include <optional>

#include "net/opcheck/harness.h"
#include "net/ops/conv.h"

namespace bidacl::opcheck {

struct ConvSpec {
  ocl::Shape x;  // NCHW, or N,C,T,H,W for Conv3d
  ocl::Shape w;  // (O, C/groups, kh, kw) or (O, C, kt, kh, kw)
  ops::Act act = ops::Act::None;
  int stride = 1;  // every spatial (and, 3-D, frame) dimension
  int groups = 1;
  bool residual = false;
  bool views = false;  // input, output and residual as channel views of wider tensors
  std::optional<ops::ConvPlan> plan;
  bool inSmall = false;  // in the small size class

  ConvSpec(ocl::Shape xs, ocl::Shape ws, ops::Act a = ops::Act::None) : x(std::move(xs)), w(std::move(ws)), act(a) {}
  ConvSpec& s(int v) { stride = v; return *this; }
  ConvSpec& g(int v) { groups = v; return *this; }
  ConvSpec& res() { residual = true; return *this; }
  ConvSpec& view() { views = true; return *this; }
  ConvSpec& force(ops::ConvPlan p) { plan = p; return *this; }
  ConvSpec& small() { inSmall = true; return *this; }
};

// Conv2d or Conv3d (as x's rank says), padding k/2, weights in ±1/sqrt(fan_in) (as PyTorch
// initialises them), bias in ±0.5, against the double-accumulating reference. Views put
// the input in channels [2, 2+C), the output in [1, 1+O), the residual in [3, 3+O) of
// wider tensors. The report names the plan the layer took; perf mode counts 2·fan_in
// FLOPs per output element and times the forward pass alone (the layer is built once).
OpCase convCase(std::string op, std::string name, const ConvSpec& s);

// ConvLayer::forwardBeside: s's layer (Conv2d or Conv3d), and beside it a layer of
// otherOut outputs, the same kernel and plan, act otherAct and a residual over the
// input's channels c0 …, against two reference convolutions. s takes no residual or
// views here.
OpCase besideCase(std::string name, const ConvSpec& s, int c0, int otherOut, ops::Act otherAct);

}  // namespace bidacl::opcheck
