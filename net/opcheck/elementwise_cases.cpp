#include "net/ops/elementwise.h"
#include "net/opcheck/harness.h"
#include "net/reference/elementwise.h"

namespace bidacl::opcheck {

std::vector<OpCase> elementwiseCases() {
  std::vector<OpCase> cases;
  const std::vector<ocl::Shape> shapes = {{1, 1, 1, 1}, {2, 3, 7, 5}, {1, 48, 33, 65}};
  const std::vector<std::pair<ops::Act, const char*>> acts = {
      {ops::Act::None, "none"},    {ops::Act::ReLU, "relu"}, {ops::Act::LeakyReLU01, "leaky"},
      {ops::Act::GELU, "gelu"},    {ops::Act::Sigmoid, "sigmoid"}, {ops::Act::Tanh, "tanh"},
      {ops::Act::ReLU6, "relu6"}, {ops::Act::LeakyReLU001, "leaky0.01"}};
  for (const auto& s : shapes) {
    const std::string sz = ocl::shapeString(s);
    for (const auto& [act, actName] : acts)
      cases.push_back({"axpby", sz + " " + actName, {input(s, -8, 8), input(s, -8, 8)}, {output(s)},
                       [act = act](DeviceIo& io) { ops::axpby(io.q, io.in[0], io.in[1], io.out[0], 0.75f, -1.5f, act); },
                       [act = act](const Hosts& h) { return Hosts{ref::axpby(h[0], h[1], 0.75f, -1.5f, act)}; },
                       s[0] == 2 && act == ops::Act::GELU});
    cases.push_back({"mul", sz, {input(s), input(s)}, {output(s)},
                     [](DeviceIo& io) { ops::mul(io.q, io.in[0], io.in[1], io.out[0]); },
                     [](const Hosts& h) { return Hosts{ref::mul(h[0], h[1])}; }, s[0] == 2});
    cases.push_back({"gruCombine", sz, {input(s), input(s, 0, 1), input(s)}, {inPlace(0)},
                     [](DeviceIo& io) { ops::gruCombine(io.q, io.in[0], io.in[1], io.in[2]); },
                     [](const Hosts& h) { return Hosts{ref::gruCombine(h[0], h[1], h[2])}; }, s[0] == 2});
  }
  // A channel view of a batched tensor: the op must honour the batch stride.
  cases.push_back({"affine", "channel view of (3,8,5,6)", {input({3, 3, 5, 6}).view(2, 3)}, {output({3, 3, 5, 6})},
                   [](DeviceIo& io) { ops::affine(io.q, io.in[0], io.out[0], 2.f, 0.5f, ops::Act::None); },
                   [](const Hosts& h) { return Hosts{ref::affine(h[0], 2.f, 0.5f, ops::Act::None)}; }, true});
  return cases;
}

}  // namespace bidacl::opcheck
