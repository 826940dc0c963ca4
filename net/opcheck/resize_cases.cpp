#include "net/ops/resize.h"
#include "net/opcheck/harness.h"
#include "net/reference/resize.h"

namespace bidacl::opcheck {
namespace {
ocl::Shape resized(ocl::Shape s, int64_t oh, int64_t ow) {
  s[s.size() - 2] = oh;
  s[s.size() - 1] = ow;
  return s;
}

OpCase resize(std::string name, Arg x, Arg out, bool align, float valueScale) {
  const int64_t oh = out.shape[out.shape.size() - 2], ow = out.shape.back();
  return {"resizeBilinear", std::move(name), {std::move(x)}, {std::move(out)},
          [align, valueScale](DeviceIo& io) { ops::resizeBilinear(io.q, io.in[0], io.out[0], align, valueScale); },
          [=](const Hosts& h) { return Hosts{ref::resizeBilinear(h[0], oh, ow, align, 0, valueScale)}; }};
}

OpCase resizeScale(std::string name, ocl::Shape in, float scale, bool align) {
  const ocl::Shape os = ops::scaledShape(in, scale);
  return {"resizeBilinearScale", std::move(name), {input(in, -3, 3)}, {output(os)},
          [scale, align](DeviceIo& io) { ops::resizeBilinearScale(io.q, io.in[0], io.out[0], scale, align); },
          [=](const Hosts& h) { return Hosts{ref::resizeBilinear(h[0], os[2], os[3], align, scale, 1.0)}; }};
}
}  // namespace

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
    cases.push_back(resize(ocl::shapeString(c.in) + " to " + std::to_string(c.oh) + "x" + std::to_string(c.ow) +
                               (c.align ? " align" : " half-pixel") + " x" + std::to_string(c.valueScale),
                           input(c.in, -3, 3), output(resized(c.in, c.oh, c.ow)), c.align, c.valueScale));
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
    cases.push_back(resizeScale(ocl::shapeString(c.in) + " scale " + std::to_string(c.scale) + (c.align ? " align" : ""),
                                c.in, c.scale, c.align));
  cases.push_back(resize("view in, view out", input({2, 2, 7, 10}).view(0, 2), output({2, 2, 12, 5}).view(1, 1), true, -0.5f));
  cases = allSmall(std::move(cases));
  // The networks' sizes (perf mode): SEA-RAFT's pyramid step, a 1/4 map up to 1/2, the
  // stabilizer's flows of 8 frames at full size down to 1/4.
  cases.push_back(atNetworkSize(resizeScale("(1,256,68,120) scale 0.5", {1, 256, 68, 120}, 0.5f, false)));
  cases.push_back(atNetworkSize(resize("(1,48,68,120) to 136x240 align", input({1, 48, 68, 120}), output({1, 48, 136, 240}), true, 1.f)));
  cases.push_back(atNetworkSize(
      resize("(8,2,544,960) to 136x240 align x0.25", input({8, 2, 544, 960}), output({8, 2, 136, 240}), true, 0.25f)));
  return cases;
}

}  // namespace bidacl::opcheck
