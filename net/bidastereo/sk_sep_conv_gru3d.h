#pragma once
#include <string>
#include <vector>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// BiDAStereo's `update_block.gru` (models/core/update.py, SKSepConvGRU3D): three separable GRU steps over B,C,T,H,W,
// horizontal (1,1,·), vertical (1,·,1), then along time (·,1,1):
//   z = σ(Cz(hx)), r = σ(Cr(hx)), q = tanh(Cq(concat(r·h, x))), h = (1−z)·h + z·q
// with hx = concat(h, x). Step 1's Cz and Cr are the large-kernel pair Conv3d (1,1,15),
// GELU, Conv3d (1,1,5) (`convz1.0`, `convz1.2`); every other gate is one Conv3d of 5 taps.
class SKSepConvGRU3D {
 public:
  SKSepConvGRU3D(ocl::Runtime& rt, const ParamScope& scope);

  // gru (1,640,T,h,w) in the layout of scale_state.h: h is updated in place, x is read,
  // the last 256 channels are overwritten. zPart (1,kZPart,T,h,w) is overwritten.
  //
  // Per step: r into the r·h slot, r·h, q into the q slot; then z, which needs the old h
  // only, into the r·h slot (free once q exists), and h = (1−z)·h + z·q. Step 1's z has
  // a GELU hidden layer that takes the r·h slot itself, so its second conv runs kZPart
  // output channels at a time, each part combined into h at once: h's channels are read
  // by nothing left in the step.
  void forward(ocl::Queue& q, const ocl::Tensor& gru, const ocl::Tensor& zPart) const;

 private:
  struct Gate {
    ops::Conv3d first;
    // After a GELU, in the large-kernel gates: the whole conv (r), or its kZPart-channel
    // slices of output channels (z).
    std::vector<ops::Conv3d> second;
  };
  struct Step {
    Gate z, r;
    ops::Conv3d q;  // input channels reordered to the (x, r·h) of the GRU tensor
  };
  static Gate gate(ocl::Runtime& rt, const ParamScope& scope, const std::string& name, int kernel, int axis,
                   bool large, int part);
  static Step step(ocl::Runtime& rt, const ParamScope& scope, int index, int axis);
  std::vector<Step> steps_;
};

}  // namespace bidacl::net
