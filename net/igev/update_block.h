#pragma once
#include <array>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net::igev {
using checkpoint::ParamScope;

// IGEV's ConvGRU (update_block.gru04/08/16): hx = [h, x]; z = σ(convz(hx) + cz),
// r = σ(convr(hx) + cr), q = tanh(convq([r⊙h, x]) + cq), h ← (1−z)⊙h + z⊙q. convz and
// convr run as one conv of 2·hidden outputs whose residual is [cz, cr] (the context
// conv's first two thirds, adjacent in memory).
class ConvGRU {
 public:
  ConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input);
  int hidden() const { return hidden_; }
  int input() const { return input_; }
  // hx (1, hidden+input, h, w): its x part already written by the caller; its h part is
  // overwritten here. h (1, hidden, h, w) updated in place. czrq: the context's
  // (1, 3·hidden, h, w) [cz, cr, cq].
  void step(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx, const ocl::Tensor& czrq) const;

 private:
  int hidden_, input_;
  ops::Conv2d convzr_, convq_;
};

// IGEV's BasicMotionEncoder: cor = ReLU(convc2 3×3(ReLU(convc1 1×1(geo)))), d =
// ReLU(convd2 3×3(ReLU(convd1 7×7(disp)))), out = ReLU(conv 3×3([cor, d])) (127 channels),
// motion = [out, disp] (128).
class MotionEncoder {
 public:
  MotionEncoder(ocl::Runtime& rt, const ParamScope& scope, int geoChannels);
  // motion: a (1,128,h,w) tensor or channel view.
  void forward(ocl::Queue& q, const ocl::Tensor& disp, const ocl::Tensor& geo, const ocl::Tensor& motion) const;

 private:
  ops::Conv2d convc1_, convc2_, convd1_, convd2_, conv_;
};

// The GRU states and context of the three levels (1/4, 1/8, 1/16).
struct GruLevels {
  std::array<ocl::Tensor, 3> net;      // hidden states h0, h1, h2
  std::array<ocl::Tensor, 3> context;  // [cz, cr, cq] per level
};

// `update_block.`, IGEV's BasicMultiUpdateBlock with 3 GRU levels, slow_fast_gru off
// (SPEC-IGEV §8): gru16, gru08, then the motion encoder and gru04, the disparity head
// (`disp_head.conv1/conv2`) and the mask features (`mask_feat_4.0`).
class UpdateBlock {
 public:
  UpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int geoChannels);
  // One iteration: updates levels.net, adds Δd to disp in place, writes the mask
  // features (1,32,h,w) into maskFeat.
  void step(ocl::Queue& q, GruLevels& levels, const ocl::Tensor& geo, const ocl::Tensor& disp,
            const ocl::Tensor& maskFeat) const;

 private:
  MotionEncoder encoder_;
  ConvGRU gru04_, gru08_, gru16_;
  ops::Conv2d dispHead1_, dispHead2_, maskFeat_;
};

}  // namespace bidacl::net::igev
