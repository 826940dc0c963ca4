#include "net/opcheck/harness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

#include "net/opcheck/placement.h"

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
  if (name == "network") return SizeClass::Network;
  throw std::invalid_argument("size class '" + name + "': expected small, full or network");
}

namespace {
bool inClass(const OpCase& c, SizeClass size) {
  switch (size) {
    case SizeClass::Small:
      return c.small && !c.network;
    case SizeClass::Full:
      return !c.network;
    case SizeClass::Network:
      return c.network;
  }
  return false;
}
}  // namespace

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
    if (inClass(c, size) &&
        (opFilters.empty() ||
         std::any_of(opFilters.begin(), opFilters.end(), [&](const std::string& f) { return contains(c.op, f); })))
      chosen.push_back(c);
  return chosen;
}

Arg input(ocl::Shape shape, float lo, float hi) {
  Arg a;
  a.shape = std::move(shape);
  a.lo = lo;
  a.hi = hi;
  return a;
}

Arg derived(Generator generate) {
  Arg a;
  a.generate = std::move(generate);
  return a;
}

Arg output(ocl::Shape shape) {
  Arg a;
  a.shape = std::move(shape);
  return a;
}

Arg inPlace(int inputIndex) {
  Arg a;
  a.inPlaceOf = inputIndex;
  return a;
}

Arg produced() {
  Arg a;
  a.produced = true;
  return a;
}

namespace {
// FNV-1a: a hash that is the same on every platform and standard library.
uint32_t fnv1a(const std::string& s, uint32_t h = 2166136261u) {
  for (unsigned char ch : s) h = (h ^ ch) * 16777619u;
  return h;
}

std::mt19937 caseGenerator(const OpCase& c, unsigned seed) {
  return std::mt19937(fnv1a(c.op + "\n" + c.name, fnv1a(std::to_string(seed))));
}

Hosts drawInputs(const OpCase& c, std::mt19937& rng) {
  Hosts h;
  for (const Arg& a : c.inputs) h.push_back(a.generate ? a.generate(rng, h) : randomHost(rng, a.shape, a.lo, a.hi));
  return h;
}

// The case's tensors on the device, and what the device call sees of them.
struct Placement {
  std::vector<Placed> in, out;
  DeviceIo io;
};

Placement place(const OpCase& c, ocl::Runtime& rt, std::mt19937& rng, const Hosts& host) {
  Placement p{{}, {}, DeviceIo{rt, rt.queue(0), host, {}, {}, {}, {}}};
  for (size_t i = 0; i < host.size(); ++i) p.in.push_back(placeInput(rt, rng, host[i], c.inputs[i]));
  for (const Arg& a : c.outputs)
    p.out.push_back(a.inPlaceOf >= 0 ? p.in.at(static_cast<size_t>(a.inPlaceOf))
                                     : a.produced ? Placed{} : placeOutput(rt, rng, a));
  for (const auto& t : p.in) p.io.in.push_back(t.view);
  for (const auto& t : p.out) p.io.out.push_back(t.view);
  return p;
}

CaseResult checkOutputs(const OpCase& c, Placement& p, const Hosts& expected) {
  CaseResult worst;
  worst.tolerance = c.tolerance;
  if (expected.size() != c.outputs.size())
    throw std::logic_error("the reference gave " + std::to_string(expected.size()) + " outputs, the case declares " +
                           std::to_string(c.outputs.size()));
  for (size_t k = 0; k < expected.size(); ++k) {
    Placed& placed = p.out[k];
    if (c.outputs[k].produced) placed.wide = placed.view = p.io.out[k];
    CaseResult r = checkPlaced(p.io.q, placed, expected[k], c.tolerance, c.outputs[k].produced);
    if (expected.size() > 1) r.detail = "output " + std::to_string(k) + ": " + r.detail;
    if (k == 0 || r.maxError > worst.maxError || std::isnan(r.maxError)) worst = r;
  }
  if (!p.io.note.empty()) worst.detail = p.io.note + ": " + worst.detail;
  return worst;
}
}  // namespace

Hosts caseInputs(const OpCase& c, unsigned seed) {
  std::mt19937 rng = caseGenerator(c, seed);
  return drawInputs(c, rng);
}

CaseRun runCase(const OpCase& c, ocl::Runtime& rt, unsigned seed) {
  CaseRun out;
  const auto start = std::chrono::steady_clock::now();
  try {
    std::mt19937 rng = caseGenerator(c, seed);
    const Hosts host = drawInputs(c, rng);
    Placement p = place(c, rt, rng, host);
    c.device(p.io);
    out.result = checkOutputs(c, p, c.reference(host));
  } catch (const std::exception& e) {
    out.result.maxError = INFINITY;
    out.result.tolerance = c.tolerance;
    out.result.detail = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

PerfRun timeCase(const OpCase& c, ocl::Runtime& rt, unsigned seed, int reps) {
  PerfRun run;
  try {
    std::mt19937 rng = caseGenerator(c, seed);
    const Hosts host = drawInputs(c, rng);
    Placement p = place(c, rt, rng, host);
    auto launch = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      c.device(p.io);
      p.io.q.finish();
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (int i = 0; i < 2; ++i) launch();
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, reps); ++i) ms.push_back(launch());
    std::sort(ms.begin(), ms.end());
    run.ms = ms[ms.size() / 2];
    double bytes = c.work.bytes;
    if (bytes == 0)
      for (const auto* list : {&p.io.in, &p.io.out})
        for (const auto& t : *list) bytes += 4.0 * t.count();
    run.gflops = c.work.flops / run.ms * 1e-6;
    run.gbs = bytes / run.ms * 1e-6;
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

std::vector<OpCase> allSmall(std::vector<OpCase> cases) {
  for (auto& c : cases) c.small = !c.network;
  return cases;
}

OpCase atNetworkSize(OpCase c, Work work) {
  c.network = true;
  c.small = false;
  c.work = work;
  return c;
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

namespace {
// "(n,c,y,x)": the position of flat index i in `shape`.
std::string position(const ocl::Shape& shape, int64_t i) {
  std::vector<int64_t> idx(shape.size());
  for (size_t d = shape.size(); d-- > 0;) {
    idx[d] = i % shape[d];
    i /= shape[d];
  }
  std::string s = "(";
  for (size_t d = 0; d < idx.size(); ++d) s += (d ? "," : "") + std::to_string(idx[d]);
  return s + ")";
}
}  // namespace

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
    r.detail = "worst at flat index " + std::to_string(worst) + " " + position(device.shape, worst) + ": device " +
               std::to_string(device.at(worst)) + ", reference " + std::to_string(reference.at(worst));
  return r;
}

}  // namespace bidacl::opcheck
