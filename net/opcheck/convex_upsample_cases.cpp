#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/convex_upsample.h"
#include "net/reference/convex_upsample.h"

namespace bidacl::opcheck {
std::vector<OpCase> convexUpsampleCases() {
  std::vector<OpCase> cases;
  // (N, F, H, W), rate, value scale: flows scale by the rate, SEA-RAFT's info does not.
  // Flows are smooth fields with pixel noise, as the networks produce, not independent
  // values whose 3×3 sums cancel.
  struct Size {
    ocl::Shape flow;
    int rate;
    float scale;
  };
  const std::vector<Size> sizes = {{{1, 1, 1, 1}, 4, 4.f}, {{2, 2, 5, 7}, 8, 8.f},  {{1, 1, 9, 4}, 4, 4.f},
                                   {{2, 4, 3, 6}, 8, 1.f}, {{1, 3, 7, 11}, 4, 1.f}, {{1, 2, 2, 3}, 2, 2.f}};
  for (const auto& s : sizes) {
    const std::string name = ocl::shapeString(s.flow) + " x" + std::to_string(s.rate) + " values x" +
                             std::to_string(static_cast<int>(s.scale));
    cases.push_back({"convexUpsample", name, [s](ocl::Runtime& rt, std::mt19937& rng) {
                       const int64_t r = s.rate;
                       const ocl::Shape ms = {s.flow[0], 9 * r * r, s.flow[2], s.flow[3]};
                       const ocl::Shape os = {s.flow[0], s.flow[1], s.flow[2] * r, s.flow[3] * r};
                       // Mask logits spread like the networks' (0.25·conv output, |m| up to ≈ 8).
                       auto f = smoothField(rng, s.flow, 20, 1, 2), m = randomHost(rng, ms, -8, 8);
                       ocl::Tensor df = toDevice(rt, f), dm = toDevice(rt, m), out(rt, os);
                       ops::convexUpsample(rt.queue(0), df, dm, out, s.rate, s.scale);
                       return compare(toHost(rt.queue(0), out), ref::convexUpsample(f, m, s.rate, s.scale));
                     }});
  }
  // Views: the x channel of a disparity-flow, the mask as channels of the update block's
  // output, the result into channels 1.. of a wider tensor.
  cases.push_back({"convexUpsample", "channel views, batch 2", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto f = smoothField(rng, {2, 1, 5, 6}, 20, 1, 2), m = randomHost(rng, {2, 144, 5, 6}, -8, 8);
                     auto df = toDeviceView(rt, f, 0, 2), dm = toDeviceView(rt, m, 3, 150);
                     auto out = toDeviceView(rt, HostTensor({2, 1, 20, 24}), 1, 3);
                     ops::convexUpsample(rt.queue(0), df.view, dm.view, out.view, 4, 4.f);
                     return compare(toHost(rt.queue(0), out.wide),
                                    embedChannels(ref::convexUpsample(f, m, 4, 4.f), 1, 3));
                   }});
  // IGEV's context upsampling: rate 4, disparities ×4, weights per full-resolution pixel.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 5, 7}, {2, 1, 1, 1}, {1, 1, 8, 16}})
    cases.push_back({"contextUpsample", ocl::shapeString(s) + " x4", [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto d = smoothField(rng, s, 30, 1, 2);
                       auto m = randomHost(rng, {s[0], 9, 4 * s[2], 4 * s[3]}, -8, 8);
                       ocl::Tensor out(rt, {s[0], 1, 4 * s[2], 4 * s[3]});
                       ops::contextUpsample(rt.queue(0), toDevice(rt, d), toDevice(rt, m), out, 4, 4.f);
                       return compare(toHost(rt.queue(0), out), ref::contextUpsample(d, m, 4, 4.f));
                     }});
  cases.push_back({"contextUpsample", "views", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto d = smoothField(rng, {2, 1, 3, 5}, 30, 1, 2), m = randomHost(rng, {2, 9, 12, 20}, -8, 8);
                     auto dd = toDeviceView(rt, d, 1, 2), dm = toDeviceView(rt, m, 0, 10);
                     auto out = toDeviceView(rt, HostTensor({2, 1, 12, 20}), 1, 3);
                     ops::contextUpsample(rt.queue(0), dd.view, dm.view, out.view, 4, 4.f);
                     return compare(toHost(rt.queue(0), out.wide), embedChannels(ref::contextUpsample(d, m, 4, 4.f), 1, 3));
                   }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
