#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/warp.h"
#include "net/reference/warp.h"

namespace bidacl::opcheck {
namespace {
Arg flowOf(ocl::Shape s) {
  return derived([s](std::mt19937& rng, const Hosts&) { return awkwardFlow(rng, s); });
}
Arg smooth(ocl::Shape s, float offset, float slope, float noise, float centre = 0.f) {
  return derived([=](std::mt19937& rng, const Hosts&) { return smoothField(rng, s, offset, slope, noise, centre); });
}

// warp or warpHorizontal of input 0 by input 1 into output 0.
OpCase warpCase(bool horizontal, std::string name, Arg x, Arg flow, Arg out, bool small) {
  DeviceCall device = [horizontal](DeviceIo& io) {
    if (horizontal)
      ops::warpHorizontal(io.q, io.in[0], io.in[1], io.out[0]);
    else
      ops::warp(io.q, io.in[0], io.in[1], io.out[0]);
  };
  ReferenceCall reference = [horizontal](const Hosts& h) {
    return Hosts{horizontal ? ref::warpHorizontal(h[0], h[1]) : ref::warp(h[0], h[1])};
  };
  return {horizontal ? "warpHorizontal" : "warp", std::move(name), {std::move(x), std::move(flow)}, {std::move(out)},
          device, reference, small};
}
}  // namespace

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
    const bool small = s.x[1] < 40;
    cases.push_back(warpCase(false, name, input(s.x), flowOf({s.flowItems, 2, s.x[2], s.x[3]}), output(s.x), small));
    for (int64_t dc : {1, 2})
      cases.push_back(warpCase(true, name + " disp channels " + std::to_string(dc), input(s.x),
                               flowOf({s.flowItems, dc, s.x[2], s.x[3]}), output(s.x), small));
  }
  // Smooth fields on rows of several 16-pixel blocks: the explicitly vectorised horizontal
  // warp's shifted-load path (the awkward flows above take its per-lane path), with
  // offsets large enough to leave the image.
  for (float offset : {3.f, 60.f})
    cases.push_back(warpCase(true, "smooth disparity, offsets within " + std::to_string(int(offset)), input({4, 5, 9, 77}),
                             smooth({2, 2, 9, 77}, offset, 0.1f, 0.3f), output({4, 5, 9, 77}), true));
  cases.push_back(
      warpCase(false, "smooth flow", input({2, 3, 21, 45}), smooth({2, 2, 21, 45}, 10.f, 0.2f, 0.5f), output({2, 3, 21, 45}), true));
  // Blocks whose 16 pixels sample one pair of rows (the 2-D warp's shifted-load path):
  // uniform flows, some leaving the image, and gently sloped ones over 20 channels (two
  // channel blocks); the steepest crosses one row inside blocks (the three-row path).
  for (float slope : {0.f, 0.02f, 0.05f})
    cases.push_back(warpCase(false, "row-aligned flow, slope " + std::to_string(slope), input({2, 20, 13, 50}),
                             smooth({2, 2, 13, 50}, 12.f, slope, 0.f), output({2, 20, 13, 50}), true));
  // Views everywhere: x = channels 1..3 of 6, flow = channels 2..3 of 5, out = channels
  // 4..6 of 9 (the untouched channels of out's parent must keep their values).
  for (bool horizontal : {false, true})
    cases.push_back(warpCase(horizontal, "channel views of batch 2", input({2, 3, 11, 7}).view(1, 2),
                             flowOf({2, 2, 11, 7}).view(2, 1), output({2, 3, 11, 7}).view(4, 2), true));
  // The networks' sizes (perf mode): the stabilizer's state and BiDAStereo's 1/4 state,
  // with smooth flows of up to 8 px and with random ones (the worst case).
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 48, 256, 512}, {4, 128, 64, 128}}) {
    const ocl::Shape fs = {s[0], 2, s[2], s[3]};
    cases.push_back(atNetworkSize(warpCase(false, ocl::shapeString(s) + " smooth flow", input(s), smooth(fs, 8, 0.01f, 0.3f),
                                           output(s), false)));
    cases.push_back(
        atNetworkSize(warpCase(false, ocl::shapeString(s) + " random flow", input(s), input(fs, -8, 8), output(s), false)));
  }
  // TFCL's warp of its 12 right maps (3 per frame, T = 4) by disparities of 5..25 px.
  for (auto [h, w] : {std::pair<int64_t, int64_t>{32, 64}, {180, 320}})
    cases.push_back(atNetworkSize(warpCase(true, "(12,256," + std::to_string(h) + "," + std::to_string(w) + ") TFCL's right maps",
                                           input({12, 256, h, w}), smooth({4, 2, h, w}, 10, 0.005f, 0.f, -15),
                                           output({12, 256, h, w}), false)));
  return cases;
}

}  // namespace bidacl::opcheck
