#pragma once
#include <vector>

#include "cl/runtime.h"
#include "net/ops/correlation.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// IGEV-Stereo's Combined_Geo_Encoding_Volume (third_party/IGEV-Stereo/core/geometry.py), radius 4, built once per
// image pair: the geometry-encoding volume G (N, C, D, h, w) and its averages over index
// pairs along D (level i: D/2^i entries), and the all-pairs row correlation of the match
// features, Σ_c left·right NOT divided by √C, pooled along the right columns per level.
struct GeoEncodingPyramid {
  std::vector<Tensor> geo;  // (N, C, D/2^i, h, w)
  RowCorrPyramid corr;      // (N, h, w, w/2^i)
  ::cl::Event ready;
};
GeoEncodingPyramid geoEncodingPyramid(Queue& q, const Tensor& geoVolume, const Tensor& left, const Tensor& right,
                                      int levels, const Events& wait = {});

// The lookup at the current disparity disp (N,1,h,w), 1/4-resolution pixels: out (N,
// levels·9·(C+1), h, w), per level [geo C·9 (channel c·9 + k), corr 9], tap k at offset
// k − 4; linear sampling with grid_sample's align_corners=True arithmetic, zeros outside.
// out may be a channel view.
::cl::Event geoEncodingLookup(Queue& q, const GeoEncodingPyramid& pyramid, const Tensor& disp, const Tensor& out,
                              const Events& wait = {});

}  // namespace bidacl::ops
