#include "net/ops/softmax.h"
#include "net/opcheck/harness.h"
#include "net/reference/softmax.h"

namespace bidacl::opcheck {
namespace {
OpCase softmax(std::string name, Arg x, Arg out) {
  return {"softmaxChannels", std::move(name), {std::move(x)}, {std::move(out)},
          [](DeviceIo& io) { ops::softmaxChannels(io.q, io.in[0], io.out[0]); },
          [](const Hosts& h) { return Hosts{ref::softmaxChannels(h[0])}; }};
}
}  // namespace

std::vector<OpCase> softmaxCases() {
  std::vector<OpCase> cases;
  // Logits up to ±40 would overflow exp without the max subtraction.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1, 1}, {2, 9, 7, 5}, {1, 2, 33, 17}, {1, 3, 4, 130}})
    cases.push_back(softmax(ocl::shapeString(s), input(s, -40, 40), output(s)));
  cases.push_back(softmax("in place on a view", input({2, 9, 5, 6}, -7, 7).view(3, 2), inPlace(0)));
  // IGEV's initial disparity: 128 candidates with logits spread like its classifier's.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 128, 5, 21}, {2, 7, 3, 3}})
    cases.push_back({"disparityRegression", ocl::shapeString(s), {input(s, -15, 15)}, {output({s[0], 1, s[2], s[3]})},
                     [](DeviceIo& io) { ops::disparityRegression(io.q, io.in[0], io.out[0]); },
                     [](const Hosts& h) { return Hosts{ref::disparityRegression(h[0])}; }});
  cases = allSmall(std::move(cases));
  cases.push_back(atNetworkSize(softmax("(1,64,136,240)", input({1, 64, 136, 240}, -40, 40), output({1, 64, 136, 240}))));
  return cases;
}

}  // namespace bidacl::opcheck
