#include "net/opcheck/harness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

namespace bidacl::opcheck {

std::vector<OpCase> allCases() {
  std::vector<OpCase> all;
  for (auto* list : {&elementwiseCases, &convCases, &convTiledCases, &warpCases, &correlationCases, &convexUpsampleCases, &normCases,
                     &poolCases, &resizeCases, &padCases, &softmaxCases, &copyCases, &costVolumeCases}) {
    auto cases = (*list)();
    all.insert(all.end(), cases.begin(), cases.end());
  }
  return all;
}

SizeClass parseSizeClass(const std::string& name) {
  if (name == "small") return SizeClass::Small;
  if (name == "full") return SizeClass::Full;
  throw std::invalid_argument("size class '" + name + "': expected small or full");
}

std::vector<OpCase> selectCases(const std::vector<OpCase>& all, const std::vector<std::string>& opFilters,
                                SizeClass size) {
  std::set<std::string> ops;
  for (const auto& c : all) ops.insert(c.op);
  auto contains = [](const std::string& op, const std::string& filter) { return op.find(filter) != std::string::npos; };
  for (const auto& f : opFilters)
    if (std::none_of(ops.begin(), ops.end(), [&](const std::string& op) { return contains(op, f); })) {
      std::string names;
      for (const auto& o : ops) names += (names.empty() ? "" : ", ") + o;
      throw std::invalid_argument("no op name contains '" + f + "'; the ops are: " + names);
    }
  std::vector<OpCase> chosen;
  for (const auto& c : all)
    if ((size == SizeClass::Full || c.small) &&
        (opFilters.empty() ||
         std::any_of(opFilters.begin(), opFilters.end(), [&](const std::string& f) { return contains(c.op, f); })))
      chosen.push_back(c);
  return chosen;
}

namespace {
// FNV-1a: a hash that is the same on every platform and standard library.
uint32_t fnv1a(const std::string& s, uint32_t h = 2166136261u) {
  for (unsigned char ch : s) h = (h ^ ch) * 16777619u;
  return h;
}
}  // namespace

CaseRun runCase(const OpCase& c, ocl::Runtime& rt, unsigned seed) {
  std::mt19937 rng(fnv1a(c.op + "\n" + c.name, fnv1a(std::to_string(seed))));
  CaseRun out;
  const auto start = std::chrono::steady_clock::now();
  try {
    out.result = c.run(rt, rng);
  } catch (const std::exception& e) {
    out.result.maxError = INFINITY;
    out.result.detail = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<OpCase> allSmall(std::vector<OpCase> cases) {
  for (auto& c : cases) c.small = true;
  return cases;
}

HostTensor randomHost(std::mt19937& rng, ocl::Shape shape, float lo, float hi) {
  HostTensor h(std::move(shape));
  std::uniform_real_distribution<float> u(lo, hi);
  for (auto& v : h.data) v = u(rng);
  return h;
}

ocl::Tensor toDevice(ocl::Runtime& rt, const HostTensor& h) {
  ocl::Tensor t(rt, h.shape);
  t.upload(rt.queue(0), h.data);
  return t;
}

HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t) { return HostTensor(t.shape(), t.download(q)); }

CaseResult compare(const HostTensor& device, const HostTensor& reference, double tol) {
  CaseResult r;
  r.tolerance = tol;
  if (device.shape != reference.shape) {
    r.maxError = INFINITY;
    r.detail = "shape " + ocl::shapeString(device.shape) + " vs reference " + ocl::shapeString(reference.shape);
    return r;
  }
  int64_t worst = -1;
  for (int64_t i = 0; i < device.count(); ++i) {
    const double d = device.at(i), e = reference.at(i);
    double err = std::abs(d - e) / std::max(1.0, std::abs(e));
    if (std::isnan(err)) err = INFINITY;
    if (worst < 0 || err > r.maxError) {
      r.maxError = err;
      worst = i;
    }
  }
  if (worst >= 0)
    r.detail = "worst at flat index " + std::to_string(worst) + ": device " + std::to_string(device.at(worst)) +
               ", reference " + std::to_string(reference.at(worst));
  return r;
}

}  // namespace bidacl::opcheck
