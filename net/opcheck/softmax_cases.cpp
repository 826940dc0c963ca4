#include "net/ops/softmax.h"
#include "net/opcheck/harness.h"
#include "net/opcheck/views.h"
#include "net/reference/softmax.h"

namespace bidacl::opcheck {

std::vector<OpCase> softmaxCases() {
  std::vector<OpCase> cases;
  // Logits up to ±40 would overflow exp without the max subtraction.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1, 1}, {2, 9, 7, 5}, {1, 2, 33, 17}, {1, 3, 4, 130}})
    cases.push_back({"softmaxChannels", ocl::shapeString(s), [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s, -40, 40);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, s);
                       ops::softmaxChannels(rt.queue(0), dx, out);
                       return compare(toHost(rt.queue(0), out), ref::softmaxChannels(x));
                     }});
  cases.push_back({"softmaxChannels", "in place on a view", [](ocl::Runtime& rt, std::mt19937& rng) {
                     ViewOutput io(rt, rng, {2, 9, 5, 6}, 3, 2);
                     auto x = toHost(rt.queue(0), io.view);
                     ops::softmaxChannels(rt.queue(0), io.view, io.view);
                     return io.check(rt.queue(0), ref::softmaxChannels(x));
                   }});
  // IGEV's initial disparity: 128 candidates with logits spread like its classifier's.
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 128, 5, 21}, {2, 7, 3, 3}})
    cases.push_back({"disparityRegression", ocl::shapeString(s), [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s, -15, 15);
                       ocl::Tensor out(rt, {s[0], 1, s[2], s[3]});
                       ops::disparityRegression(rt.queue(0), toDevice(rt, x), out);
                       return compare(toHost(rt.queue(0), out), ref::disparityRegression(x));
                     }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
