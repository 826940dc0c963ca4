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
    for (const auto& [act, actName] : acts) {
      cases.push_back({"axpby", sz + " " + actName, [s, act = act](ocl::Runtime& rt, std::mt19937& rng) {
                         auto a = randomHost(rng, s, -8, 8), b = randomHost(rng, s, -8, 8);
                         ocl::Tensor da = toDevice(rt, a), db = toDevice(rt, b), out(rt, s);
                         ops::axpby(rt.queue(0), da, db, out, 0.75f, -1.5f, act);
                         return compare(toHost(rt.queue(0), out), ref::axpby(a, b, 0.75f, -1.5f, act));
                       }});
      cases.back().small = s[0] == 2 && act == ops::Act::GELU;
    }
    cases.push_back({"mul", sz, [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto a = randomHost(rng, s), b = randomHost(rng, s);
                       ocl::Tensor da = toDevice(rt, a), db = toDevice(rt, b), out(rt, s);
                       ops::mul(rt.queue(0), da, db, out);
                       return compare(toHost(rt.queue(0), out), ref::mul(a, b));
                     }});
    cases.back().small = s[0] == 2;
    cases.push_back({"gruCombine", sz, [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto h = randomHost(rng, s), z = randomHost(rng, s, 0, 1), q = randomHost(rng, s);
                       ocl::Tensor dh = toDevice(rt, h), dz = toDevice(rt, z), dq = toDevice(rt, q);
                       ops::gruCombine(rt.queue(0), dh, dz, dq);
                       return compare(toHost(rt.queue(0), dh), ref::gruCombine(h, z, q));
                     }});
    cases.back().small = s[0] == 2;
  }
  // A channel view of a batched tensor: the op must honour the batch stride.
  cases.push_back({"affine", "channel view of (3,8,5,6)", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto a = randomHost(rng, {3, 8, 5, 6});
                     ocl::Tensor da = toDevice(rt, a), out(rt, {3, 3, 5, 6});
                     ops::affine(rt.queue(0), da.channels(2, 3), out, 2.f, 0.5f, ops::Act::None);
                     ref::HostTensor expect({3, 3, 5, 6});
                     for (int n = 0; n < 3; ++n)
                       for (int c = 0; c < 3; ++c)
                         for (int y = 0; y < 5; ++y)
                           for (int x = 0; x < 6; ++x) expect(n, c, y, x) = 2.f * a(n, c + 2, y, x) + 0.5f;
                     return compare(toHost(rt.queue(0), out), expect);
                   }});
  cases.back().small = true;
  return cases;
}

}  // namespace bidacl::opcheck
