#include "net/ops/resize.h"
#include "net/opcheck/harness.h"
#include "net/opcheck/views.h"
#include "net/reference/resize.h"

namespace bidacl::opcheck {

std::vector<OpCase> resizeCases() {
  std::vector<OpCase> cases;
  struct Sized {
    ocl::Shape in;
    int64_t oh, ow;
    bool align;
    float valueScale;
  };
  const std::vector<Sized> sized = {
      {{1, 2, 68, 120}, 34, 60, true, 0.5f},   // a flow from 1/4 to 1/8
      {{1, 2, 17, 30}, 68, 120, true, 4.f},    // and from 1/16 back up
      {{2, 3, 7, 5}, 13, 9, true, 1.f},        // ×2 − 1 upsampling of M (align corners)
      {{2, 3, 7, 5}, 14, 10, true, 1.f},       // ×2
      {{1, 1, 1, 1}, 3, 4, true, 2.f},         // single pixel
      {{1, 1, 5, 4}, 1, 1, true, 1.f},         // to a single pixel
      {{2, 2, 9, 11}, 4, 23, false, 1.f},      // size= with half-pixel centres
      {{1, 3, 2, 3, 5}, 5, 9, true, 0.25f}};   // 5-D (B, C, T, H, W)
  for (const auto& c : sized)
    cases.push_back({"resizeBilinear",
                     ocl::shapeString(c.in) + " to " + std::to_string(c.oh) + "x" + std::to_string(c.ow) +
                         (c.align ? " align" : " half-pixel") + " x" + std::to_string(c.valueScale),
                     [c](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, c.in, -3, 3);
                       ocl::Shape os = c.in;
                       os[os.size() - 2] = c.oh;
                       os[os.size() - 1] = c.ow;
                       ocl::Tensor dx = toDevice(rt, x), out(rt, os);
                       ops::resizeBilinear(rt.queue(0), dx, out, c.align, c.valueScale);
                       return compare(toHost(rt.queue(0), out),
                                      ref::resizeBilinear(x, c.oh, c.ow, c.align, 0, c.valueScale));
                     }});
  struct Scaled {
    ocl::Shape in;
    float scale;
    bool align;
  };
  // ×0.5 with align_corners=False is SEA-RAFT's correlation pyramid (odd sizes floor).
  const std::vector<Scaled> scaled = {{{1, 1, 2, 2}, 0.5f, false},   {{2, 3, 17, 31}, 0.5f, false},
                                      {{1, 4, 34, 60}, 0.5f, false}, {{1, 2, 9, 13}, 2.f, false},
                                      {{1, 2, 9, 13}, 0.75f, false}, {{1, 2, 9, 13}, 0.5f, true}};
  for (const auto& c : scaled)
    cases.push_back({"resizeBilinearScale",
                     ocl::shapeString(c.in) + " scale " + std::to_string(c.scale) + (c.align ? " align" : ""),
                     [c](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, c.in, -3, 3);
                       const ocl::Shape os = ops::scaledShape(c.in, c.scale);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, os);
                       ops::resizeBilinearScale(rt.queue(0), dx, out, c.scale, c.align);
                       return compare(toHost(rt.queue(0), out),
                                      ref::resizeBilinear(x, os[2], os[3], c.align, c.scale, 1.0));
                     }});
  cases.push_back({"resizeBilinear", "view in, view out", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 2, 7, 10});
                     ViewOutput out(rt, rng, {2, 2, 12, 5}, 1, 1);
                     ops::resizeBilinear(rt.queue(0), toDeviceView(rt, rng, x, 0, 2), out.view, true, -0.5f);
                     return out.check(rt.queue(0), ref::resizeBilinear(x, 12, 5, true, 0, -0.5));
                   }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
