#pragma once
#include <array>
#include <optional>
#include <vector>

#include "net/igev/feature.h"
#include "net/igev/hourglass.h"
#include "net/igev/update_block.h"
#include "net/raft_family/multi_basic_encoder.h"

namespace bidacl::net {

// Intermediate tensors of one forward, for the parity tests (golden/igevstereo names).
// Filled only when a trace is passed; the training-only initial-disparity upsampling
// (spx_4, spx_2, spx) runs only when initDispUp is requested.
struct IgevTrace {
  igev::BackboneTrace backboneLeft;
  igev::FeatureMaps featureLeft, featureRight;
  ocl::Tensor stem2x, stem4x, stem2y, stem4y;
  ocl::Tensor matchLeft, matchRight;
  ocl::Tensor gwcVolume, hourglassInput, geoEncodingVolume;
  ocl::Tensor classifierLogits, initDisp;
  std::array<std::array<ocl::Tensor, 2>, 3> cnet;  // before tanh / ReLU
  ocl::Tensor geoFeatIter0;
  std::array<ocl::Tensor, 3> netIter1;
  std::vector<ocl::Tensor> dispLow;  // [0] init_disp, [k] after iteration k
  ocl::Tensor maskFeat, spx2GruOut, spxGruLogits;
  std::vector<ocl::Tensor> dispUp;   // every iteration upsampled (test_mode=False)
  bool wantInitDispUp = false;
  ocl::Tensor initDispUp;
  // The geo-encoding lookup at a given disparity (1/4 res), checked against geo_probe_out.
  std::optional<ocl::Tensor> geoProbeDisp;
  ocl::Tensor geoProbeOut;
};

// IGEV-Stereo, release configuration (third_party/IGEV-Stereo/core/igev_stereo.py
// and the wrapper models/igev_stereo_model.py): MobileNetV2 features, group-wise
// correlation volume filtered by a 3-D hourglass into the geometry-encoding volume,
// initial disparity by soft-argmin, then ConvGRU iterations on the combined geo-encoding
// lookups, context upsampling of the last disparity.
class IgevStereo {
 public:
  static constexpr int kMaxDisp = 512;

  IgevStereo(ocl::Runtime& rt, const ParamScope& scope);
  // left, right (1,3,H,W) RGB 0..255 → (1,1,H,W) POSITIVE disparity in pixels; pads to /32
  // (replicate, InputPadder) and crops back.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters = 32) const;
  // The same on inputs already divisible by 32, with an optional trace.
  ocl::Tensor forwardPadded(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters,
                            IgevTrace* trace = nullptr) const;

 private:
  struct Stem {
    igev::BasicConv first;
    ops::Conv2d second;
  };
  static Stem stem(ocl::Runtime& rt, const ParamScope& scope, int in, int out);
  static ocl::Tensor runStem(ocl::Queue& q, const Stem& s, const ocl::Tensor& x);
  // left: the left image's feature maps with x4 = [f4, stem_4x] (96 channels).
  ocl::Tensor geometryVolume(ocl::Queue& q, const ocl::Tensor& matchLeft, const ocl::Tensor& matchRight,
                             const igev::FeatureMaps& left, IgevTrace* trace) const;
  ocl::Tensor initialDispUp(ocl::Queue& q, const ocl::Tensor& featureLeft0, const ocl::Tensor& stem2x,
                            const ocl::Tensor& initDisp) const;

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
