#include "net/ops/norm.h"
#include "net/opcheck/harness.h"
#include "net/reference/norm.h"

namespace bidacl::opcheck {
namespace {
// Inputs whose mean is large against their spread, where one-pass variance fails.
constexpr float kLo = 2.f, kHi = 5.f;

// x, then a weight and a bias per channel (as device vectors and host values).
std::vector<Arg> withAffine(Arg x, int64_t channels, float wLo = 0.5f, float wHi = 2.f) {
  return {std::move(x), input({channels}, wLo, wHi), input({channels}, -1.f, 1.f)};
}

OpCase instanceNorm(std::string name, Arg x, Arg out, ops::Act act) {
  return {"instanceNorm", std::move(name), {std::move(x)}, {std::move(out)},
          [act](DeviceIo& io) { ops::instanceNorm(io.q, io.in[0], io.out[0], act); },
          [act](const Hosts& h) { return Hosts{ref::instanceNorm(h[0], act)}; }};
}

OpCase batchNorm(std::string name, std::vector<Arg> in, Arg out, ops::Act act) {
  return {"batchNormBatchStats", std::move(name), std::move(in), {std::move(out)},
          [act](DeviceIo& io) { ops::batchNormBatchStats(io.q, io.in[0], io.in[1], io.in[2], io.out[0], act); },
          [act](const Hosts& h) { return Hosts{ref::batchNormBatchStats(h[0], h[1].data, h[2].data, act)}; }};
}

OpCase layerNorm(std::string name, std::vector<Arg> in, Arg out) {
  return {"layerNormChannels", std::move(name), std::move(in), {std::move(out)},
          [](DeviceIo& io) { ops::layerNormChannels(io.q, io.in[0], io.in[1], io.in[2], io.out[0]); },
          [](const Hosts& h) { return Hosts{ref::layerNormChannels(h[0], h[1].data, h[2].data)}; }};
}
}  // namespace

std::vector<OpCase> normCases() {
  std::vector<OpCase> cases;
  const std::vector<std::pair<ocl::Shape, ops::Act>> shapes = {
      {{1, 1, 1, 1}, ops::Act::None}, {{2, 3, 7, 5}, ops::Act::ReLU}, {{1, 2, 97, 131}, ops::Act::None},
      {{2, 5, 33, 17}, ops::Act::ReLU}, {{1, 4, 20, 36}, ops::Act::LeakyReLU001}};
  for (const auto& [s, act] : shapes) {
    const std::string name = ocl::shapeString(s) + (act == ops::Act::ReLU ? " relu" : act == ops::Act::LeakyReLU001 ? " leaky0.01" : "");
    cases.push_back(instanceNorm(name, input(s, kLo, kHi), output(s), act));
    cases.push_back(batchNorm(name, withAffine(input(s, kLo, kHi), s[1]), output(s), act));
    cases.push_back(layerNorm(name, withAffine(input(s, kLo, kHi), s[1]), output(s)));
  }
  // SEA-RAFT's ConvNeXt width, and a plane larger than the work-group many times over.
  cases.push_back(layerNorm("(1,384,9,11)", withAffine(input({1, 384, 9, 11}, -3, 3), 384, -2.f, 2.f), output({1, 384, 9, 11})));
  cases.push_back(batchNorm("(1,6,67,129) image-pair stem", withAffine(input({1, 6, 67, 129}), 6, -2.f, 2.f),
                            output({1, 6, 67, 129}), ops::Act::ReLU));
  // Channel views in and out (batch 2), and in place on a view.
  const ocl::Shape v = {2, 3, 9, 7};
  cases.push_back(instanceNorm("view in, view out", input(v, kLo, kHi).view(2, 1), output(v).view(1, 2), ops::Act::ReLU));
  cases.push_back(instanceNorm("in place on a view", input(v, -7, 7).view(2, 1), inPlace(0), ops::Act::None));
  cases.push_back(batchNorm("in place on a view", withAffine(input(v, -7, 7).view(1, 3), v[1]), inPlace(0), ops::Act::None));
  cases.push_back({"layerNormChannels", "view in, in place view out", withAffine(input(v, kLo, kHi).view(1, 0), v[1]),
                   {output(v).view(2, 2)},
                   [](DeviceIo& io) {
                     ops::layerNormChannels(io.q, io.in[0], io.in[1], io.in[2], io.out[0]);
                     ops::layerNormChannels(io.q, io.out[0], io.in[1], io.in[2], io.out[0]);
                   },
                   [](const Hosts& h) {
                     return Hosts{ref::layerNormChannels(ref::layerNormChannels(h[0], h[1].data, h[2].data), h[1].data, h[2].data)};
                   }});
  cases = allSmall(std::move(cases));
  // The networks' sizes (perf mode): an encoder's 1/2 stage, BiDAStereo's 1/4 features,
  // SEA-RAFT's ConvNeXt blocks. The norms read their input three times: bytes count it once.
  const ocl::Shape half = {1, 64, 272, 480}, quarter = {2, 96, 136, 240}, convNext = {1, 384, 68, 120};
  cases.push_back(atNetworkSize(instanceNorm(ocl::shapeString(half) + " relu", input(half), output(half), ops::Act::ReLU)));
  cases.push_back(atNetworkSize(batchNorm(ocl::shapeString(half) + " relu", withAffine(input(half), 64), output(half), ops::Act::ReLU)));
  cases.push_back(atNetworkSize(instanceNorm(ocl::shapeString(quarter) + " in place", input(quarter), inPlace(0), ops::Act::None)));
  cases.push_back(atNetworkSize(layerNorm(ocl::shapeString(convNext), withAffine(input(convNext), 384), output(convNext))));
  return cases;
}

}  // namespace bidacl::opcheck
