// IGEV-Stereo's cost-volume ops: the group-wise correlation volume, the feature
// attention's broadcast, the geo-encoding lookup.
#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/cost_volume.h"
#include "net/ops/geo_encoding.h"
#include "net/reference/cost_volume.h"

namespace bidacl::opcheck {
namespace {
// Matching features with the spread of IGEV's (std ≈ 0.7, |f| up to ≈ 4).
Arg features(ocl::Shape s) { return input(std::move(s), -1.5f, 1.5f); }

OpCase groupwise(std::string name, Arg l, Arg r, int groups, int64_t D) {
  const ocl::Shape f = l.shape;
  return {"groupwiseCorrelation", std::move(name), {std::move(l), std::move(r)}, {output({f[0], groups, D, f[2], f[3]})},
          [groups](DeviceIo& io) { ops::groupwiseCorrelation(io.q, io.in[0], io.in[1], io.out[0], groups); },
          [groups, D](const Hosts& h) { return Hosts{ref::groupwiseCorrelation(h[0], h[1], groups, D)}; }};
}

OpCase scaleFrames(std::string name, Arg v, Arg a, Arg out) {
  return {"scaleFrames", std::move(name), {std::move(v), std::move(a)}, {std::move(out)},
          [](DeviceIo& io) { ops::scaleFrames(io.q, io.in[0], io.in[1], io.out[0]); },
          [](const Hosts& h) { return Hosts{ref::scaleFrames(h[0], h[1])}; }};
}
}  // namespace

std::vector<OpCase> costVolumeCases() {
  std::vector<OpCase> cases;
  struct Gwc {
    ocl::Shape f;
    int groups;
    int64_t D;
  };
  // Widths below, at and above a vector; D beyond the width (planes of zeros).
  for (const Gwc& s : std::vector<Gwc>{{{1, 96, 4, 40}, 8, 16}, {{2, 24, 5, 13}, 2, 20}, {{1, 8, 3, 16}, 8, 5}})
    cases.push_back(groupwise(ocl::shapeString(s.f) + " g" + std::to_string(s.groups) + " D" + std::to_string(s.D),
                              features(s.f), features(s.f), s.groups, s.D));
  cases.push_back(groupwise("channel views", features({1, 16, 3, 20}).view(2, 2), features({1, 16, 3, 20}).view(0, 1), 4, 7));
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 8, 6, 4, 20}, {2, 3, 2, 5, 7}})
    cases.push_back(scaleFrames(ocl::shapeString(s) + " in place", input(s), input({s[0], s[1], s[3], s[4]}, 0, 1), inPlace(0)));
  // The 5-D volumes as channel views of wider ones.
  cases.push_back(scaleFrames("channel views", input({2, 3, 4, 2, 18}).view(1, 1), input({2, 3, 2, 18}, 0, 1),
                              output({2, 3, 4, 2, 18}).view(2, 1)));
  struct Geo {
    ocl::Shape volume;  // (N, C, D, h, w)
    int64_t features;
    float slope, noise;  // of the disparity field
  };
  // Disparities over the whole range and beyond it (taps off both ends of both signals);
  // odd D and w exercise the floor of the pooled level; a smooth field takes the
  // vectorised path of blocks that touch few disparity planes.
  for (const Geo& s : std::vector<Geo>{
           {{1, 8, 32, 6, 40}, 24, 0.8f, 1.5f}, {{2, 3, 17, 3, 9}, 5, 0.8f, 1.5f}, {{1, 8, 32, 5, 70}, 16, 0.05f, 0.f}}) {
    const int64_t n = s.volume[0], h = s.volume[3], w = s.volume[4];
    const ocl::Shape disp = {n, 1, h, w};
    const float offset = static_cast<float>(s.volume[2]) / 2;
    const int64_t channels = 2 * 9 * (s.volume[1] + 1);
    cases.push_back({"geoEncodingLookup", "volume " + ocl::shapeString(s.volume) + " features " + std::to_string(s.features) + (s.noise > 0 ? "" : " smooth"),
                     {input(s.volume, -0.1f, 0.1f), features({n, s.features, h, w}), features({n, s.features, h, w}),
                      derived([disp, offset, s](std::mt19937& rng, const Hosts&) {
                        return smoothField(rng, disp, offset, s.slope, s.noise);
                      })},
                     {output({n, channels, h, w}).view(1, 1)},
                     [](DeviceIo& io) {
                       const auto pyr = ops::geoEncodingPyramid(io.q, io.in[0], io.in[1], io.in[2], 2);
                       ops::geoEncodingLookup(io.q, pyr, io.in[3], io.out[0]);
                     },
                     [](const Hosts& h) { return Hosts{ref::geoEncoding(h[0], h[1], h[2], h[3], 2)}; }});
  }
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
