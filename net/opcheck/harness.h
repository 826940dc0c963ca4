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
struct OpCase {
  std::string op;
  std::string name;
  std::function<CaseResult(ocl::Runtime&, std::mt19937&)> run;
};

// Every case of every op: the oracle harness shared by the tests and `bidacl selftest`.
std::vector<OpCase> allCases();

// Per-op case lists (one per op family, each beside its op).
std::vector<OpCase> elementwiseCases();
std::vector<OpCase> warpCases();
std::vector<OpCase> correlationCases();
std::vector<OpCase> convexUpsampleCases();
std::vector<OpCase> alignmentFilterCases();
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
HostTensor randomHost(std::mt19937& rng, ocl::Shape shape, float lo = -1.f, float hi = 1.f);
ocl::Tensor toDevice(ocl::Runtime& rt, const HostTensor& h);
HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t);
// Compares element by element: |a − b| ≤ tol·max(1, |b|).
CaseResult compare(const HostTensor& device, const HostTensor& reference, double tol = 1e-5);

}  // namespace bidacl::opcheck
