#pragma once
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "net/reference/host_tensor.h"

namespace bidacl::opcheck {

using ref::HostTensor;

// The outcome of one op case: the device result against the CPU reference.
struct CaseResult {
  double maxError = 0;   // max |device − reference| / max(1, |reference|)
  double tolerance = 0;  // the bound maxError must meet
  bool passed() const { return maxError <= tolerance; }
  std::string detail;    // where the worst element is, or what went wrong
};

// One op on one set of shapes, run on a device and checked against its reference.
// small: the case belongs to the small size class, the subset that still reaches every
// kernel and every plan (awkward sizes, views, batches above 1) at a cost a simulator
// such as Oclgrind, which interprets every work-item, can afford.
struct OpCase {
  std::string op;
  std::string name;
  std::function<CaseResult(ocl::Runtime&, std::mt19937&)> run;
  bool small = false;
};

// Every case of every op of the engine: the oracle harness shared by the tests and
// `bidacl selftest` (which add the video layer's, video/filter/alignment_filter_cases.h).
std::vector<OpCase> allCases();

enum class SizeClass { Small, Full };
SizeClass parseSizeClass(const std::string& name);  // "small" or "full"; throws otherwise

// The cases of `size` whose op name contains one of `opFilters` (every op when there is
// none). Throws, listing the op names, when a filter matches no op.
std::vector<OpCase> selectCases(const std::vector<OpCase>& all, const std::vector<std::string>& opFilters,
                                SizeClass size);

// One case run with a generator of its own, seeded from `seed` and a hash of its op and
// name, so it sees the same inputs whichever other cases run (`selftest --op X`
// reproduces a full run's failure). An exception is a failure with its message.
struct CaseRun {
  CaseResult result;
  double seconds = 0;  // wall time of the case, transfers and reference included
};
CaseRun runCase(const OpCase& c, ocl::Runtime& rt, unsigned seed);

// Per-op case lists (one per op family, each beside its op).
std::vector<OpCase> elementwiseCases();
std::vector<OpCase> warpCases();
std::vector<OpCase> correlationCases();
std::vector<OpCase> convexUpsampleCases();
std::vector<OpCase> normCases();
std::vector<OpCase> poolCases();
std::vector<OpCase> resizeCases();
std::vector<OpCase> padCases();
std::vector<OpCase> softmaxCases();
std::vector<OpCase> copyCases();
std::vector<OpCase> convCases();
std::vector<OpCase> convTiledCases();
std::vector<OpCase> costVolumeCases();

// Helpers for writing cases.
// `cases`, every one marked as of the small size class (a family whose cases are all cheap).
std::vector<OpCase> allSmall(std::vector<OpCase> cases);
HostTensor randomHost(std::mt19937& rng, ocl::Shape shape, float lo = -1.f, float hi = 1.f);
ocl::Tensor toDevice(ocl::Runtime& rt, const HostTensor& h);
HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t);
// Compares element by element: |a − b| ≤ tol·max(1, |b|).
CaseResult compare(const HostTensor& device, const HostTensor& reference, double tol = 1e-5);

}  // namespace bidacl::opcheck
