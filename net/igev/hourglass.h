#pragma once
#include "net/igev/feature_att.h"
#include "net/igev/feature.h"

namespace bidacl::net::igev {

// `cost_agg.`, IGEV's hourglass(8) (third_party/IGEV-Stereo/core/igev_stereo.py): three stride-2
// BasicConv 3-D stages with feature attention from the left image's f8, f16, f32, then two
// transposed-conv stages that concatenate [up-sampled, skip] and aggregate (agg_0, agg_1), and conv1_up
// (no BN, no activation) back to 8 channels at the input size: the geometry-encoding volume.
class Hourglass {
 public:
  Hourglass(ocl::Runtime& rt, const ParamScope& scope, int in);
  // cost (1, in, D, h, w), D, h, w divisible by 8 → (1, 8, D, h, w).
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& cost, const FeatureMaps& left) const;

 private:
  struct Stage {
    BasicConv down, same;
  };
  struct Agg {
    BasicConv reduce, a, b;
  };
  static Stage stage(ocl::Runtime& rt, const ParamScope& scope, int in, int out);
  static Agg agg(ocl::Runtime& rt, const ParamScope& scope, int in, int out);
  int in_;
  Stage conv1_, conv2_, conv3_;
  BasicConv conv3Up_, conv2Up_, conv1Up_;
  Agg agg0_, agg1_;
  FeatureAtt att8_, att16_, att32_, attUp16_, attUp8_;
};

}  // namespace bidacl::net::igev
