#include "net/ops/pad.h"
#include "net/opcheck/harness.h"
#include "net/reference/pad.h"

namespace bidacl::opcheck {
namespace {
OpCase pad(std::string name, Arg x, Arg out, const ops::Padding& p, ops::PadMode mode) {
  return {"pad", std::move(name), {std::move(x)}, {std::move(out)},
          [p, mode](DeviceIo& io) { ops::pad(io.q, io.in[0], io.out[0], p, mode); },
          [p, mode](const Hosts& h) { return Hosts{ref::pad(h[0], p, mode)}; }};
}

OpCase unpad(std::string name, const ocl::Shape& in, const ops::Padding& p) {
  return {"unpad", std::move(name), {input(ops::paddedShape(in, p))}, {output(in)},
          [p](DeviceIo& io) { ops::unpad(io.q, io.in[0], io.out[0], p); },
          [p, in](const Hosts& h) { return Hosts{ref::crop(h[0], p.top, p.left, in[in.size() - 2], in.back())}; }};
}
}  // namespace

std::vector<OpCase> padCases() {
  std::vector<OpCase> cases;
  struct Padded {
    ocl::Shape in;
    int divisor;
    ops::PadMode mode;
  };
  const std::vector<Padded> list = {{{1, 3, 37, 45}, 32, ops::PadMode::Replicate},
                                    {{2, 1, 9, 7}, 8, ops::PadMode::Replicate},
                                    {{1, 1, 1, 1}, 8, ops::PadMode::Replicate},
                                    {{2, 3, 16, 17}, 8, ops::PadMode::Zero},
                                    {{1, 2, 5, 50}, 8, ops::PadMode::Zero},
                                    {{1, 2, 3, 5, 6}, 8, ops::PadMode::Replicate}};
  for (const auto& c : list) {
    const std::string name = ocl::shapeString(c.in) + " /" + std::to_string(c.divisor) +
                             (c.mode == ops::PadMode::Zero ? " zero" : " replicate");
    const auto p = ops::inputPadderPadding(c.in[c.in.size() - 2], c.in.back(), c.divisor);
    cases.push_back(pad(name, input(c.in), output(ops::paddedShape(c.in, p)), p, c.mode));
    cases.push_back(unpad(name, c.in, p));
  }
  const ops::Padding asymmetric{5, 0, 1, 7};
  cases.push_back(pad("asymmetric, larger than the image", input({2, 2, 3, 4}),
                      output(ops::paddedShape({2, 2, 3, 4}, asymmetric)), asymmetric, ops::PadMode::Replicate));
  const ops::Padding p{3, 4, 2, 1};
  cases.push_back(pad("view in, view out", input({2, 3, 5, 9}).view(2, 1), output(ops::paddedShape({2, 3, 5, 9}, p)).view(1, 2),
                      p, ops::PadMode::Replicate));
  cases.push_back({"crop", "view in, view out", {input({2, 3, 11, 13}).view(0, 1)}, {output({2, 3, 4, 9}).view(2, 0)},
                   [](DeviceIo& io) { ops::crop(io.q, io.in[0], io.out[0], 6, 3); },
                   [](const Hosts& h) { return Hosts{ref::crop(h[0], 6, 3, 4, 9)}; }});
  cases = allSmall(std::move(cases));
  // The networks' size (perf mode): 8 frames of 540x960 padded to a multiple of 32 and back.
  const ocl::Shape frames = {8, 3, 540, 960};
  const auto to32 = ops::inputPadderPadding(540, 960, 32);
  cases.push_back(atNetworkSize(
      pad(ocl::shapeString(frames) + " /32 replicate", input(frames), output(ops::paddedShape(frames, to32)), to32, ops::PadMode::Replicate)));
  cases.push_back(atNetworkSize(unpad(ocl::shapeString(frames) + " /32", frames, to32)));
  return cases;
}

}  // namespace bidacl::opcheck
