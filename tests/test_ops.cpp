// Every op of the kernel library against its CPU reference (net/opcheck), on the test
// device, and the harness that runs them: its seeding, its size classes, its checks.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include "net/opcheck/harness.h"
#include "net/ops/copy.h"
#include "tests/support.h"
#include "video/filter/alignment_filter_cases.h"

using namespace bidacl;

TEST_CASE("every op matches its CPU reference; a case run alone sees a full run's inputs") {
  const auto cases = opcheck::selectCases(opcheck::allCasesWithVideo(), {}, opcheck::SizeClass::Full);
  REQUIRE(!cases.empty());
  std::map<std::string, opcheck::CaseResult> full;
  for (const auto& c : cases) {
    CAPTURE(c.op);
    CAPTURE(c.name);
    const auto r = opcheck::runCase(c, test::runtime(), 1234).result;
    INFO(r.detail);
    CHECK(r.maxError <= r.tolerance);
    full[c.op + "\n" + c.name] = r;
  }
  // As `selftest --op`: the same worst element with the same values.
  const auto alone = opcheck::selectCases(cases, {"warpLocalCorrelation", "filterStep"}, opcheck::SizeClass::Full);
  REQUIRE(alone.size() > 2);
  for (const auto& c : alone) {
    CAPTURE(c.name);
    const auto r = opcheck::runCase(c, test::runtime(), 1234).result;
    CHECK(r.maxError == full.at(c.op + "\n" + c.name).maxError);
    CHECK(r.detail == full.at(c.op + "\n" + c.name).detail);
  }
}

TEST_CASE("the small size class reaches every op; network sizes are perf mode's only; an unknown op is refused") {
  const auto all = opcheck::allCasesWithVideo();
  std::set<std::string> ops, small, network;
  for (const auto& c : opcheck::selectCases(all, {}, opcheck::SizeClass::Full)) {
    ops.insert(c.op);
    CHECK(!c.network);
  }
  for (const auto& c : opcheck::selectCases(all, {}, opcheck::SizeClass::Small)) small.insert(c.op);
  CHECK(small == ops);
  for (const auto& c : opcheck::selectCases(all, {}, opcheck::SizeClass::Network)) {
    CHECK(c.network);
    network.insert(c.op);
  }
  for (const char* op : {"warp", "corrLookup", "instanceNorm", "avgPool", "pad", "copy", "convexUpsample"})
    CHECK(network.count(op) == 1);
  CHECK_THROWS_WITH_AS(opcheck::selectCases(all, {"warp", "noSuchOp"}, opcheck::SizeClass::Full),
                       doctest::Contains("warpHorizontal"), std::invalid_argument);
  const auto two = opcheck::selectCases(all, {"warpHorizontal", "Conv3dTiled"}, opcheck::SizeClass::Full);
  std::set<std::string> twoOps;
  for (const auto& c : two) twoOps.insert(c.op);
  CHECK(twoOps == std::set<std::string>{"warpHorizontal", "Conv3dTiled"});
}

namespace {
// A case with one (2,5,6,7) input and one output of it, copied by the device call.
opcheck::OpCase copyCase(const std::string& name, opcheck::DeviceCall device, int64_t outBefore = 0) {
  return {"probe", name, {opcheck::input({2, 5, 6, 7})}, {opcheck::output({2, 5, 6, 7}).view(outBefore, outBefore ? 1 : 0)},
          std::move(device), [](const opcheck::Hosts& h) { return opcheck::Hosts{h[0]}; }};
}

// Copies the input, then overwrites element (1, 2, 3, 4) of the output with its value + 0.5.
void copyOffByOne(opcheck::DeviceIo& io) {
  ops::copy(io.q, io.in[0], io.out[0]);
  opcheck::HostTensor plane({1, 1, 6, 7});
  const auto& x = io.host[0];
  std::copy_n(x.data.begin() + (1 * 5 + 2) * 42, 42, plane.data.begin());
  plane.data[3 * 7 + 4] += 0.5f;
  io.out[0].items(1, 1).channels(2, 1).upload(io.q, plane.data);
}
}  // namespace

TEST_CASE("the harness catches a wrong device result at its position, views included") {
  auto& rt = test::runtime();
  const auto right = opcheck::runCase(copyCase("copy", [](opcheck::DeviceIo& io) { ops::copy(io.q, io.in[0], io.out[0]); }), rt, 1);
  CHECK(right.result.passed());
  CHECK(right.result.maxError == 0);
  const auto dense = opcheck::runCase(copyCase("off by one", copyOffByOne), rt, 1).result;
  CHECK_FALSE(dense.passed());
  CHECK(dense.maxError == doctest::Approx(0.5));  // inputs lie in [-1, 1]: the error is absolute
  CHECK(dense.detail.find("worst at flat index " + std::to_string(((1 * 5 + 2) * 6 + 3) * 7 + 4) + " (1,2,3,4)") !=
        std::string::npos);
  // In a view of channels [3, 8) of 9 the position is the parent's.
  const auto viewed = opcheck::runCase(copyCase("off by one in a view", copyOffByOne, 3), rt, 1).result;
  CHECK_FALSE(viewed.passed());
  CHECK(viewed.detail.find("(1,5,3,4)") != std::string::npos);
  // A device call that throws fails with its message.
  const auto thrown =
      opcheck::runCase(copyCase("throws", [](opcheck::DeviceIo&) { throw std::runtime_error("no device"); }), rt, 1).result;
  CHECK_FALSE(thrown.passed());
  CHECK(thrown.detail == "no device");
}

TEST_CASE("a case's inputs depend on its name and the seed, not on the cases run before it") {
  const auto a = copyCase("a", {}), b = copyCase("b", {});
  const auto first = opcheck::caseInputs(a, 1).at(0).data;
  opcheck::caseInputs(b, 1);
  CHECK(opcheck::caseInputs(a, 1).at(0).data == first);
  CHECK(opcheck::caseInputs(b, 1).at(0).data != first);
  CHECK(opcheck::caseInputs(a, 2).at(0).data != first);
}

TEST_CASE("perf mode times a case's device call and rates its work") {
  auto c = copyCase("copy", [](opcheck::DeviceIo& io) { ops::copy(io.q, io.in[0], io.out[0]); });
  c.work.flops = 1e6;
  const auto run = opcheck::timeCase(c, test::runtime(), 1, 3);
  CHECK(run.error.empty());
  CHECK(run.ms > 0);
  CHECK(run.gflops == doctest::Approx(1e6 / run.ms * 1e-6));
  CHECK(run.gbs == doctest::Approx(2 * 4.0 * 2 * 5 * 6 * 7 / run.ms * 1e-6));
  const auto failing = opcheck::timeCase(copyCase("throws", [](opcheck::DeviceIo&) { throw std::runtime_error("no"); }),
                                         test::runtime(), 1, 3);
  CHECK(failing.error == "no");
}
