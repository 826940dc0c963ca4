#pragma once
#include <any>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "net/reference/host_tensor.h"

namespace bidacl::opcheck {

using ref::HostTensor;
using Hosts = std::vector<HostTensor>;

// The outcome of one op case: the device result against the CPU reference.
struct CaseResult {
  double maxError = 0;   // max |device − reference| / max(1, |reference|)
  double tolerance = 0;  // the bound maxError must meet
  bool passed() const { return maxError <= tolerance; }
  std::string detail;    // where the worst element is, or what went wrong
};

// Values of a derived input (a flow field, structured data), drawn from the case's
// generator; `earlier` holds the inputs declared before it.
using Generator = std::function<HostTensor(std::mt19937& rng, const Hosts& earlier)>;

// One tensor a case reads or writes, as the case declares it; the harness allocates,
// fills and transfers it.
struct Arg {
  ocl::Shape shape;
  float lo = -1.f, hi = 1.f;  // an input's uniform random values
  Generator generate;         // or its derived values
  // A channel view: channels [before, before + C) of a wider tensor whose other
  // channels hold random values (and, for an output, must keep them).
  int64_t before = 0, after = 0;
  int inPlaceOf = -1;     // an output that is input k itself (views included)
  bool produced = false;  // an output the device call creates (it assigns io.out[k])
  Arg& view(int64_t channelsBefore, int64_t channelsAfter) {
    before = channelsBefore;
    after = channelsAfter;
    return *this;
  }
};
Arg input(ocl::Shape shape, float lo = -1.f, float hi = 1.f);
Arg derived(Generator generate);
Arg output(ocl::Shape shape);
Arg inPlace(int inputIndex);
// A produced output is compared as a flat sequence: the op chooses its layout (the
// levels of a correlation pyramid).
Arg produced();

// What a device call gets: the runtime, its queue, the inputs on the host (for layers
// built from weights) and on the device, and the outputs.
struct DeviceIo {
  ocl::Runtime& rt;
  ocl::Queue& q;
  const Hosts& host;
  std::vector<ocl::Tensor> in, out;
  std::string note;  // prefixed to the report (e.g. the plan a layer chose)
  // What a device call keeps between launches on the same tensors (perf mode launches it
  // repeatedly): a layer built from the weights, the pyramid a lookup reads.
  std::any cache;
};
// Enqueues the op: reads io.in, writes io.out.
using DeviceCall = std::function<void(DeviceIo& io)>;
// The expected outputs, in the order of the case's outputs, from the host inputs.
using ReferenceCall = std::function<Hosts(const Hosts& in)>;

// A launch's work for perf mode. bytes 0: every input read once and every output
// written once (the least traffic the op can have).
struct Work {
  double flops = 0, bytes = 0;
};

// One op on one set of shapes, run on a device and checked against its reference.
// small: the case belongs to the small size class, the subset that still reaches every
// kernel and every plan (awkward sizes, views, batches above 1) at a cost a simulator
// such as Oclgrind, which interprets every work-item, can afford.
// network: a size the networks run at, for perf mode only (too large to check against
// the reference in a selftest). For example:
//   {"mul", "(2,3,7,5)", {input(s), input(s, 0, 1)}, {output(s)},
//    [](DeviceIo& io) { ops::mul(io.q, io.in[0], io.in[1], io.out[0]); },
//    [](const Hosts& h) { return Hosts{ref::mul(h[0], h[1])}; }, /*small=*/true}
struct OpCase {
  std::string op;
  std::string name;
  std::vector<Arg> inputs, outputs;
  DeviceCall device;
  ReferenceCall reference;
  bool small = false;
  double tolerance = 1e-5;
  Work work = {};
  bool network = false;
};

// Every case of every op of the engine: the oracle harness shared by the tests and
// `bidacl selftest` (which add the video layer's, video/filter/alignment_filter_cases.h).
std::vector<OpCase> allCases();

// Small ⊂ Full: the checked cases. Network: the perf-mode cases at the networks' sizes.
enum class SizeClass { Small, Full, Network };
SizeClass parseSizeClass(const std::string& name);  // "small", "full" or "network"; throws otherwise

// The cases of `size` whose op name contains one of `opFilters` (every op when there is
// none). Throws, listing the op names, when a filter matches no op.
std::vector<OpCase> selectCases(const std::vector<OpCase>& all, const std::vector<std::string>& opFilters,
                                SizeClass size);

// The host inputs of a case: drawn from a generator of its own, seeded from `seed` and a
// hash of its op and name, so it sees the same inputs whichever other cases run
// (`selftest --op X` reproduces a full run's failure).
Hosts caseInputs(const OpCase& c, unsigned seed);

// One case run: inputs transferred (views placed), the device call, the reference, every
// output compared (the worst reported). An exception is a failure with its message.
struct CaseRun {
  CaseResult result;
  double seconds = 0;  // wall time of the case, transfers and reference included
};
CaseRun runCase(const OpCase& c, ocl::Runtime& rt, unsigned seed);

// Perf mode: the device call's wall time per launch (queue finished), median of `reps`
// after two warm-up launches, and the rates its declared work gives.
struct PerfRun {
  double ms = 0, gflops = 0, gbs = 0;
  std::string error;  // what went wrong, if anything
};
PerfRun timeCase(const OpCase& c, ocl::Runtime& rt, unsigned seed, int reps);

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
// `cases`, every checked one marked as of the small size class (a family whose cases are all cheap).
std::vector<OpCase> allSmall(std::vector<OpCase> cases);
// `c` at a network size: perf mode only, with the work it declares.
OpCase atNetworkSize(OpCase c, Work work = {});

// Helpers for tests that check ops by hand.
HostTensor randomHost(std::mt19937& rng, ocl::Shape shape, float lo = -1.f, float hi = 1.f);
ocl::Tensor toDevice(ocl::Runtime& rt, const HostTensor& h);
HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t);
// Compares element by element: |a − b| ≤ tol·max(1, |b|).
CaseResult compare(const HostTensor& device, const HostTensor& reference, double tol = 1e-5);

}  // namespace bidacl::opcheck
