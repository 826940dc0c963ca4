#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::ref {

// IGEV-Stereo's cost-volume ops (net/ops/cost_volume.h, net/ops/geo_encoding.h), sums in
// double.

// (N, groups, D, H, W): mean over each group's channels of left(x)·right(x − d), 0 for x < d.
HostTensor groupwiseCorrelation(const HostTensor& left, const HostTensor& right, int groups, int64_t disparities);

// volume (N, C, D, H, W) times scale (N, C, H, W) broadcast over D.
HostTensor scaleFrames(const HostTensor& volume, const HostTensor& scale);

// Combined_Geo_Encoding_Volume(left, right, geoVolume)(disp) with radius 4: the geo
// pyramid by pair averages along D, the unscaled row correlation pooled along x2, both
// sampled through grid_sample's coordinate round trip. → (N, levels·9·(C+1), h, w).
HostTensor geoEncoding(const HostTensor& geoVolume, const HostTensor& left, const HostTensor& right,
                       const HostTensor& disp, int levels);

}  // namespace bidacl::ref
