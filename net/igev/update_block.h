#pragma once
#include <array>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"
#include "net/raft_family/conv_gru.h"

namespace bidacl::net::igev {
using checkpoint::ParamScope;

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
// (third_party/IGEV-Stereo/core/update.py): gru16, gru08, then the motion encoder and gru04, the disparity head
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
  // RAFT-Stereo's ConvGRU with the context terms: update_block.gru04/08/16.
  net::ConvGRU gru04_, gru08_, gru16_;
  ops::Conv2d dispHead1_, dispHead2_, maskFeat_;
};

}  // namespace bidacl::net::igev
