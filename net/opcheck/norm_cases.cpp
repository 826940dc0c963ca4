#include "net/ops/norm.h"
#include "net/opcheck/harness.h"
#include "net/opcheck/views.h"
#include "net/reference/norm.h"

namespace bidacl::opcheck {
namespace {
// Inputs whose mean is large against their spread, where one-pass variance fails.
constexpr float kLo = 2.f, kHi = 5.f;

std::vector<float> randomValues(std::mt19937& rng, int64_t n, float lo, float hi) {
  return randomHost(rng, {n}, lo, hi).data;
}

ocl::Tensor vectorOnDevice(ocl::Runtime& rt, const std::vector<float>& v) {
  return toDevice(rt, HostTensor({static_cast<int64_t>(v.size())}, v));
}
}  // namespace

std::vector<OpCase> normCases() {
  std::vector<OpCase> cases;
  const std::vector<std::pair<ocl::Shape, ops::Act>> shapes = {
      {{1, 1, 1, 1}, ops::Act::None}, {{2, 3, 7, 5}, ops::Act::ReLU}, {{1, 2, 97, 131}, ops::Act::None},
      {{2, 5, 33, 17}, ops::Act::ReLU}, {{1, 4, 20, 36}, ops::Act::LeakyReLU001}};
  for (const auto& [s, act] : shapes) {
    const std::string name = ocl::shapeString(s) + (act == ops::Act::ReLU ? " relu" : act == ops::Act::LeakyReLU001 ? " leaky0.01" : "");
    cases.push_back({"instanceNorm", name, [s = s, act = act](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s, kLo, kHi);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, s);
                       ops::instanceNorm(rt.queue(0), dx, out, act);
                       return compare(toHost(rt.queue(0), out), ref::instanceNorm(x, act));
                     }});
    cases.push_back({"batchNormBatchStats", name, [s = s, act = act](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s, kLo, kHi);
                       auto w = randomValues(rng, s[1], 0.5f, 2.f), b = randomValues(rng, s[1], -1.f, 1.f);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, s);
                       ops::batchNormBatchStats(rt.queue(0), dx, vectorOnDevice(rt, w), vectorOnDevice(rt, b), out,
                                                act);
                       return compare(toHost(rt.queue(0), out), ref::batchNormBatchStats(x, w, b, act));
                     }});
    cases.push_back({"layerNormChannels", name, [s = s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s, kLo, kHi);
                       auto w = randomValues(rng, s[1], 0.5f, 2.f), b = randomValues(rng, s[1], -1.f, 1.f);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, s);
                       ops::layerNormChannels(rt.queue(0), dx, vectorOnDevice(rt, w), vectorOnDevice(rt, b), out);
                       return compare(toHost(rt.queue(0), out), ref::layerNormChannels(x, w, b));
                     }});
  }
  // SEA-RAFT's ConvNeXt width, and a plane larger than the work-group many times over.
  cases.push_back({"layerNormChannels", "(1,384,9,11)", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {1, 384, 9, 11}, -3, 3);
                     auto w = randomValues(rng, 384, -2.f, 2.f), b = randomValues(rng, 384, -1.f, 1.f);
                     ocl::Tensor dx = toDevice(rt, x), out(rt, x.shape);
                     ops::layerNormChannels(rt.queue(0), dx, vectorOnDevice(rt, w), vectorOnDevice(rt, b), out);
                     return compare(toHost(rt.queue(0), out), ref::layerNormChannels(x, w, b));
                   }});
  cases.push_back({"batchNormBatchStats", "(1,6,67,129) image-pair stem", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {1, 6, 67, 129}, -1, 1);
                     auto w = randomValues(rng, 6, -2.f, 2.f), b = randomValues(rng, 6, -1.f, 1.f);
                     ocl::Tensor dx = toDevice(rt, x), out(rt, x.shape);
                     ops::batchNormBatchStats(rt.queue(0), dx, vectorOnDevice(rt, w), vectorOnDevice(rt, b), out,
                                              ops::Act::ReLU);
                     return compare(toHost(rt.queue(0), out), ref::batchNormBatchStats(x, w, b, ops::Act::ReLU));
                   }});
  // Channel views in and out (batch 2), and in place on a view.
  const ocl::Shape v = {2, 3, 9, 7};
  cases.push_back({"instanceNorm", "view in, view out", [v](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, v, kLo, kHi);
                     ViewOutput out(rt, rng, v, 1, 2);
                     ops::instanceNorm(rt.queue(0), toDeviceView(rt, rng, x, 2, 1), out.view, ops::Act::ReLU);
                     return out.check(rt.queue(0), ref::instanceNorm(x, ops::Act::ReLU));
                   }});
  cases.push_back({"instanceNorm", "in place on a view", [v](ocl::Runtime& rt, std::mt19937& rng) {
                     ViewOutput io(rt, rng, v, 2, 1);
                     auto x = toHost(rt.queue(0), io.view);
                     ops::instanceNorm(rt.queue(0), io.view, io.view);
                     return io.check(rt.queue(0), ref::instanceNorm(x, ops::Act::None));
                   }});
  cases.push_back({"batchNormBatchStats", "in place on a view", [v](ocl::Runtime& rt, std::mt19937& rng) {
                     ViewOutput io(rt, rng, v, 1, 3);
                     auto x = toHost(rt.queue(0), io.view);
                     auto w = randomValues(rng, v[1], 0.5f, 2.f), b = randomValues(rng, v[1], -1.f, 1.f);
                     ops::batchNormBatchStats(rt.queue(0), io.view, vectorOnDevice(rt, w), vectorOnDevice(rt, b),
                                              io.view);
                     return io.check(rt.queue(0), ref::batchNormBatchStats(x, w, b, ops::Act::None));
                   }});
  cases.push_back({"layerNormChannels", "view in, in place view out", [v](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, v, kLo, kHi);
                     auto w = randomValues(rng, v[1], 0.5f, 2.f), b = randomValues(rng, v[1], -1.f, 1.f);
                     ViewOutput out(rt, rng, v, 2, 2);
                     ops::layerNormChannels(rt.queue(0), toDeviceView(rt, rng, x, 1, 0), vectorOnDevice(rt, w),
                                            vectorOnDevice(rt, b), out.view);
                     ops::layerNormChannels(rt.queue(0), out.view, vectorOnDevice(rt, w), vectorOnDevice(rt, b),
                                            out.view);
                     const auto once = ref::layerNormChannels(x, w, b);
                     return out.check(rt.queue(0), ref::layerNormChannels(once, w, b));
                   }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
