#include "net/ops/pad.h"
#include "net/opcheck/harness.h"
#include "net/opcheck/views.h"
#include "net/reference/pad.h"

namespace bidacl::opcheck {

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
    cases.push_back({"pad", name, [c](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, c.in);
                       const auto p = ops::inputPadderPadding(c.in[c.in.size() - 2], c.in.back(), c.divisor);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, ops::paddedShape(c.in, p));
                       ops::pad(rt.queue(0), dx, out, p, c.mode);
                       return compare(toHost(rt.queue(0), out), ref::pad(x, p, c.mode));
                     }});
    cases.push_back({"unpad", name, [c](ocl::Runtime& rt, std::mt19937& rng) {
                       const auto p = ops::inputPadderPadding(c.in[c.in.size() - 2], c.in.back(), c.divisor);
                       auto padded = randomHost(rng, ops::paddedShape(c.in, p));
                       ocl::Tensor dx = toDevice(rt, padded), out(rt, c.in);
                       ops::unpad(rt.queue(0), dx, out, p);
                       return compare(toHost(rt.queue(0), out),
                                      ref::crop(padded, p.top, p.left, c.in[c.in.size() - 2], c.in.back()));
                     }});
  }
  cases.push_back({"pad", "asymmetric, larger than the image", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 2, 3, 4});
                     const ops::Padding p{5, 0, 1, 7};
                     ocl::Tensor dx = toDevice(rt, x), out(rt, ops::paddedShape(x.shape, p));
                     ops::pad(rt.queue(0), dx, out, p);
                     return compare(toHost(rt.queue(0), out), ref::pad(x, p, ops::PadMode::Replicate));
                   }});
  cases.push_back({"pad", "view in, view out", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 3, 5, 9});
                     const ops::Padding p{3, 4, 2, 1};
                     ViewOutput out(rt, rng, ops::paddedShape(x.shape, p), 1, 2);
                     ops::pad(rt.queue(0), toDeviceView(rt, rng, x, 2, 1), out.view, p);
                     return out.check(rt.queue(0), ref::pad(x, p, ops::PadMode::Replicate));
                   }});
  cases.push_back({"crop", "view in, view out", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 3, 11, 13});
                     ViewOutput out(rt, rng, {2, 3, 4, 9}, 2, 0);
                     ops::crop(rt.queue(0), toDeviceView(rt, rng, x, 0, 1), out.view, 6, 3);
                     return out.check(rt.queue(0), ref::crop(x, 6, 3, 4, 9));
                   }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
