#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/warp.h"
#include "net/reference/warp.h"

namespace bidacl::opcheck {

std::vector<OpCase> warpCases() {
  std::vector<OpCase> cases;
  // (N, C, H, W) of x and the flow batch.
  struct Size {
    ocl::Shape x;
    int64_t flowItems;
  };
  const std::vector<Size> sizes = {{{1, 1, 1, 1}, 1},  {{2, 3, 7, 5}, 2},    {{1, 2, 9, 13}, 1},
                                   {{6, 5, 6, 11}, 2}, {{1, 48, 17, 70}, 1}, {{3, 1, 1, 9}, 3}};
  for (const auto& s : sizes) {
    const std::string name = ocl::shapeString(s.x) + " flow batch " + std::to_string(s.flowItems);
    const ocl::Shape fs = {s.flowItems, 2, s.x[2], s.x[3]};
    cases.push_back({"warp", name, [s, fs](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s.x), f = awkwardFlow(rng, fs);
                       ocl::Tensor dx = toDevice(rt, x), df = toDevice(rt, f), out(rt, s.x);
                       ops::warp(rt.queue(0), dx, df, out);
                       return compare(toHost(rt.queue(0), out), ref::warp(x, f));
                     }});
    const bool small = s.x[1] < 40;
    cases.back().small = small;
    for (int64_t dc : {1, 2})
      cases.push_back({"warpHorizontal", name + " disp channels " + std::to_string(dc),
                       [s, fs, dc](ocl::Runtime& rt, std::mt19937& rng) {
                         auto x = randomHost(rng, s.x), d = awkwardFlow(rng, {fs[0], dc, fs[2], fs[3]});
                         ocl::Tensor dx = toDevice(rt, x), dd = toDevice(rt, d), out(rt, s.x);
                         ops::warpHorizontal(rt.queue(0), dx, dd, out);
                         return compare(toHost(rt.queue(0), out), ref::warpHorizontal(x, d));
                       },
                       small});
  }
  // Smooth fields on rows of several 16-pixel blocks: the explicitly vectorised horizontal
  // warp's shifted-load path (the awkward flows above take its per-lane path), with
  // offsets large enough to leave the image.
  for (float offset : {3.f, 60.f})
    cases.push_back({"warpHorizontal", "smooth disparity, offsets within " + std::to_string(int(offset)),
                     [offset](ocl::Runtime& rt, std::mt19937& rng) {
                       const ocl::Shape xs = {4, 5, 9, 77};
                       auto x = randomHost(rng, xs), d = smoothField(rng, {2, 2, 9, 77}, offset, 0.1f, 0.3f);
                       ocl::Tensor dx = toDevice(rt, x), dd = toDevice(rt, d), out(rt, xs);
                       ops::warpHorizontal(rt.queue(0), dx, dd, out);
                       return compare(toHost(rt.queue(0), out), ref::warpHorizontal(x, d));
                     },
                     true});
  cases.push_back({"warp", "smooth flow", [](ocl::Runtime& rt, std::mt19937& rng) {
                     const ocl::Shape xs = {2, 3, 21, 45};
                     auto x = randomHost(rng, xs), f = smoothField(rng, {2, 2, 21, 45}, 10.f, 0.2f, 0.5f);
                     ocl::Tensor dx = toDevice(rt, x), df = toDevice(rt, f), out(rt, xs);
                     ops::warp(rt.queue(0), dx, df, out);
                     return compare(toHost(rt.queue(0), out), ref::warp(x, f));
                   },
                   true});
  // Views everywhere: x = channels 1..3 of 6, flow = channels 2..3 of 5, out = channels
  // 4..6 of 9 (the untouched channels of out's parent must keep their values).
  for (bool horizontal : {false, true})
    cases.push_back({horizontal ? "warpHorizontal" : "warp", "channel views of batch 2",
                     [horizontal](ocl::Runtime& rt, std::mt19937& rng) {
                       const ocl::Shape xs = {2, 3, 11, 7};
                       auto x = randomHost(rng, xs), f = awkwardFlow(rng, {2, 2, 11, 7});
                       auto dx = toDeviceView(rt, x, 1, 6), df = toDeviceView(rt, f, 2, 5);
                       auto out = toDeviceView(rt, HostTensor(xs), 4, 9);
                       if (horizontal)
                         ops::warpHorizontal(rt.queue(0), dx.view, df.view, out.view);
                       else
                         ops::warp(rt.queue(0), dx.view, df.view, out.view);
                       const auto expect = horizontal ? ref::warpHorizontal(x, f) : ref::warp(x, f);
                       return compare(toHost(rt.queue(0), out.wide), embedChannels(expect, 4, 9));
                     },
                     true});
  return cases;
}

}  // namespace bidacl::opcheck
