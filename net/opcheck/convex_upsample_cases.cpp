#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/convex_upsample.h"
#include "net/reference/convex_upsample.h"

namespace bidacl::opcheck {
namespace {
// Flows and disparities are smooth fields with pixel noise, as the networks produce, not
// independent values whose 3×3 sums cancel.
Arg field(ocl::Shape s, float offset) {
  return derived([s, offset](std::mt19937& rng, const Hosts&) { return smoothField(rng, s, offset, 1, 2); });
}
// Mask logits spread like the networks' (0.25·conv output, |m| up to ≈ 8).
Arg mask(ocl::Shape s) { return input(std::move(s), -8, 8); }

OpCase convexUpsample(std::string name, Arg flow, Arg m, Arg out, int rate, float scale) {
  return {"convexUpsample", std::move(name), {std::move(flow), std::move(m)}, {std::move(out)},
          [rate, scale](DeviceIo& io) { ops::convexUpsample(io.q, io.in[0], io.in[1], io.out[0], rate, scale); },
          [rate, scale](const Hosts& h) { return Hosts{ref::convexUpsample(h[0], h[1], rate, scale)}; }};
}

OpCase contextUpsample(std::string name, Arg disparity, Arg m, Arg out) {
  return {"contextUpsample", std::move(name), {std::move(disparity), std::move(m)}, {std::move(out)},
          [](DeviceIo& io) { ops::contextUpsample(io.q, io.in[0], io.in[1], io.out[0], 4, 4.f); },
          [](const Hosts& h) { return Hosts{ref::contextUpsample(h[0], h[1], 4, 4.f)}; }};
}
}  // namespace

std::vector<OpCase> convexUpsampleCases() {
  std::vector<OpCase> cases;
  // (N, F, H, W), rate, value scale: flows scale by the rate, SEA-RAFT's info does not.
  struct Size {
    ocl::Shape flow;
    int rate;
    float scale;
  };
  const std::vector<Size> sizes = {{{1, 1, 1, 1}, 4, 4.f}, {{2, 2, 5, 7}, 8, 8.f},  {{1, 1, 9, 4}, 4, 4.f},
                                   {{2, 4, 3, 6}, 8, 1.f}, {{1, 3, 7, 11}, 4, 1.f}, {{1, 2, 2, 3}, 2, 2.f}};
  for (const auto& s : sizes) {
    const int64_t r = s.rate;
    const std::string name = ocl::shapeString(s.flow) + " x" + std::to_string(s.rate) + " values x" +
                             std::to_string(static_cast<int>(s.scale));
    cases.push_back(convexUpsample(name, field(s.flow, 20), mask({s.flow[0], 9 * r * r, s.flow[2], s.flow[3]}),
                                   output({s.flow[0], s.flow[1], s.flow[2] * r, s.flow[3] * r}), s.rate, s.scale));
  }
  // Views: the x channel of a disparity-flow, the mask as channels of the update block's
  // output, the result into channels 1.. of a wider tensor.
  cases.push_back(convexUpsample("channel views, batch 2", field({2, 1, 5, 6}, 20).view(0, 1),
                                 mask({2, 144, 5, 6}).view(3, 3), output({2, 1, 20, 24}).view(1, 1), 4, 4.f));
  // IGEV's context upsampling: rate 4, disparities ×4, weights per full-resolution pixel.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 5, 7}, {2, 1, 1, 1}, {1, 1, 8, 16}})
    cases.push_back(contextUpsample(ocl::shapeString(s) + " x4", field(s, 30), mask({s[0], 9, 4 * s[2], 4 * s[3]}),
                                    output({s[0], 1, 4 * s[2], 4 * s[3]})));
  cases.push_back(contextUpsample("views", field({2, 1, 3, 5}, 30).view(1, 0), mask({2, 9, 12, 20}).view(0, 1),
                                  output({2, 1, 12, 20}).view(1, 1)));
  cases = allSmall(std::move(cases));
  // The networks' sizes (perf mode): a 2-channel flow upsampled to 256x512.
  for (int rate : {4, 8}) {
    const int64_t h = 256 / rate, w = 512 / rate;
    cases.push_back(atNetworkSize(convexUpsample("(1,2," + std::to_string(h) + "," + std::to_string(w) + ") x" +
                                                     std::to_string(rate) + " to 256x512",
                                                 input({1, 2, h, w}, -8, 8), mask({1, 9 * rate * rate, h, w}),
                                                 output({1, 2, 256, 512}), rate, float(rate))));
  }
  return cases;
}

}  // namespace bidacl::opcheck
