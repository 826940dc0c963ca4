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
HostTensor features(std::mt19937& rng, ocl::Shape s) { return randomHost(rng, std::move(s), -1.5f, 1.5f); }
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
    cases.push_back({"groupwiseCorrelation", ocl::shapeString(s.f) + " g" + std::to_string(s.groups) + " D" +
                                                 std::to_string(s.D),
                     [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto l = features(rng, s.f), r = features(rng, s.f);
                       ocl::Tensor out(rt, {s.f[0], s.groups, s.D, s.f[2], s.f[3]});
                       ops::groupwiseCorrelation(rt.queue(0), toDevice(rt, l), toDevice(rt, r), out, s.groups);
                       return compare(toHost(rt.queue(0), out), ref::groupwiseCorrelation(l, r, s.groups, s.D));
                     }});
  cases.push_back({"groupwiseCorrelation", "channel views", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto l = features(rng, {1, 16, 3, 20}), r = features(rng, {1, 16, 3, 20});
                     auto dl = toDeviceView(rt, l, 2, 20), dr = toDeviceView(rt, r, 0, 17);
                     ocl::Tensor out(rt, {1, 4, 7, 3, 20});
                     ops::groupwiseCorrelation(rt.queue(0), dl.view, dr.view, out, 4);
                     return compare(toHost(rt.queue(0), out), ref::groupwiseCorrelation(l, r, 4, 7));
                   }});
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 8, 6, 4, 20}, {2, 3, 2, 5, 7}})
    cases.push_back({"scaleFrames", ocl::shapeString(s) + " in place", [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto v = randomHost(rng, s), a = randomHost(rng, {s[0], s[1], s[3], s[4]}, 0, 1);
                       ocl::Tensor dv = toDevice(rt, v);
                       ops::scaleFrames(rt.queue(0), dv, toDevice(rt, a), dv);
                       return compare(toHost(rt.queue(0), dv), ref::scaleFrames(v, a));
                     }});
  cases.push_back({"scaleFrames", "channel views", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto v = randomHost(rng, {2, 3, 4, 2, 18}), a = randomHost(rng, {2, 3, 2, 18}, 0, 1);
                     // The 5-D volumes as channel views of wider ones (frames and rows merged
                     // for the host-side embedding).
                     const auto asPlanes = [](HostTensor t) {
                       t.shape = {t.dim(0), t.dim(1), t.dim(2) * t.dim(3), t.dim(4)};
                       return t;
                     };
                     ocl::Tensor vWide(rt, {2, 5, 4, 2, 18}), outWide(rt, {2, 6, 4, 2, 18});
                     vWide.upload(rt.queue(0), embedChannels(asPlanes(v), 1, 5).data);
                     outWide.upload(rt.queue(0), embedChannels(asPlanes(HostTensor(v.shape)), 2, 6).data);
                     ops::scaleFrames(rt.queue(0), vWide.channels(1, 3), toDevice(rt, a), outWide.channels(2, 3));
                     HostTensor expect = embedChannels(asPlanes(ref::scaleFrames(v, a)), 2, 6);
                     expect.shape = outWide.shape();
                     return compare(toHost(rt.queue(0), outWide), expect);
                   }});
  struct Geo {
    ocl::Shape volume;  // (N, C, D, h, w)
    int64_t features;
  };
  // Disparities over the whole range and beyond it (taps off both ends of both signals);
  // odd D and w exercise the floor of the pooled level.
  for (const Geo& s : std::vector<Geo>{{{1, 8, 32, 6, 40}, 24}, {{2, 3, 17, 3, 9}, 5}})
    cases.push_back({"geoEncodingLookup", "volume " + ocl::shapeString(s.volume) + " features " +
                                              std::to_string(s.features),
                     [s](ocl::Runtime& rt, std::mt19937& rng) {
                       const int64_t n = s.volume[0], h = s.volume[3], w = s.volume[4];
                       auto g = randomHost(rng, s.volume, -0.1f, 0.1f);
                       auto l = features(rng, {n, s.features, h, w}), r = features(rng, {n, s.features, h, w});
                       auto disp = smoothField(rng, {n, 1, h, w}, static_cast<float>(s.volume[2]) / 2, 0.8f, 1.5f);
                       const int64_t channels = 2 * 9 * (s.volume[1] + 1);
                       auto out = toDeviceView(rt, HostTensor({n, channels, h, w}), 1, channels + 2);
                       auto& q = rt.queue(0);
                       const auto pyr = ops::geoEncodingPyramid(q, toDevice(rt, g), toDevice(rt, l), toDevice(rt, r), 2);
                       ops::geoEncodingLookup(q, pyr, toDevice(rt, disp), out.view);
                       return compare(toHost(q, out.wide),
                                      embedChannels(ref::geoEncoding(g, l, r, disp, 2), 1, channels + 2));
                     }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
