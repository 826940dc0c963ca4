#pragma once
#include <array>

#include "net/igev/feature.h"
#include "net/igev/hourglass.h"
#include "net/igev/update_block.h"
#include "net/raft_family/multi_basic_encoder.h"
#include "net/taps.h"

namespace bidacl::net {

// IGEV-Stereo, release configuration (third_party/IGEV-Stereo/core/igev_stereo.py
// and the wrapper models/igev_stereo_model.py): MobileNetV2 features, group-wise
// correlation volume filtered by a 3-D hourglass into the geometry-encoding volume,
// initial disparity by soft-argmin, then ConvGRU iterations on the combined geo-encoding
// lookups, context upsampling of the last disparity.
class IgevStereo {
 public:
  static constexpr int kMaxDisp = 512;
  static constexpr int kCorrLevels = 2;  // of the geo-encoding pyramid

  IgevStereo(ocl::Runtime& rt, const ParamScope& scope);
  // left, right (1,3,H,W) RGB 0..255 → (1,1,H,W) POSITIVE disparity in pixels; pads to /32
  // (replicate, InputPadder) and crops back.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters = 32) const;
  // The same on inputs already divisible by 32. Taps (golden/igevstereo): the feature's
  // with _left and _right after their names; feature_{left,right}_{4,8,16,32};
  // stem_2x, stem_4x, stem_2y, stem_4y; match_left, match_right; gwc_volume,
  // hourglass_input, geo_encoding_volume (1,8,D/4,h,w); classifier_logits; init_disp;
  // init_disp_up (the training-only spx_4, spx_2, spx upsampling, run for this tap
  // alone); cnet_l<level>_<0, 1> before tanh / ReLU; geo_feat_iter0 and
  // net_l<level>_iter1 (the first iteration); disp_low_iters, init_disp and each
  // iteration's; disp_up_iters, each iteration upsampled (test_mode=False); mask_feat_4,
  // spx_2_gru_out and spx_gru_logits of the last iteration.
  ocl::Tensor forwardPadded(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters,
                            Tap tap = {}) const;

 private:
  struct Stem {
    igev::BasicConv first;
    ops::Conv2d second;
  };
  static Stem stem(ocl::Runtime& rt, const ParamScope& scope, int in, int out);
  static ocl::Tensor runStem(ocl::Queue& q, const Stem& s, const ocl::Tensor& x);
  // left: the left image's feature maps with x4 = [f4, stem_4x] (96 channels).
  ocl::Tensor geometryVolume(ocl::Queue& q, const ocl::Tensor& matchLeft, const ocl::Tensor& matchRight,
                             const igev::FeatureMaps& left, Tap tap) const;
  ocl::Tensor initialDispUp(ocl::Queue& q, const ocl::Tensor& featureLeft0, const ocl::Tensor& stem2x,
                            const ocl::Tensor& initDisp) const;
  // spx_2_gru, spx_gru and the context upsampling of disp (1,1,h,w) → (1,1,4h,4w).
  ocl::Tensor upsampledDisparity(ocl::Queue& q, const ocl::Tensor& maskFeat, const ocl::Tensor& stem2x,
                                 const ocl::Tensor& disp, Tap tap) const;

  igev::Feature feature_;
  Stem stem2_, stem4_;
  igev::BasicConv conv_;
  ops::Conv2d desc_;
  igev::BasicConv corrStem_;
  igev::FeatureAtt corrFeatureAtt_;
  igev::Hourglass costAgg_;
  ops::Conv3d classifier_;
  MultiBasicEncoder cnet_;
  std::array<ops::Conv2d, 3> contextZqr_;
  igev::UpdateBlock updateBlock_;
  igev::Conv2x spx2Gru_;
  ops::ConvTranspose2x spxGru_;
  Stem spx4_;
  igev::Conv2x spx2_;
  ops::ConvTranspose2x spx_;
};

}  // namespace bidacl::net
