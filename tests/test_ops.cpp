// Every op of the kernel library against its CPU reference (net/opcheck), on the test device.
#include <doctest/doctest.h>

#include <set>

#include "net/opcheck/harness.h"
#include "tests/support.h"
#include "video/filter/alignment_filter_cases.h"

using namespace bidacl;

TEST_CASE("every op matches its CPU reference") {
  const auto cases = opcheck::allCasesWithVideo();
  REQUIRE(!cases.empty());
  for (const auto& c : cases) {
    CAPTURE(c.op);
    CAPTURE(c.name);
    const auto r = opcheck::runCase(c, test::runtime(), 1234).result;
    INFO(r.detail);
    CHECK(r.maxError <= r.tolerance);
  }
}

TEST_CASE("the small size class reaches every op; an unknown op is refused with the op names") {
  const auto all = opcheck::allCasesWithVideo();
  std::set<std::string> ops, small;
  for (const auto& c : all) ops.insert(c.op);
  for (const auto& c : opcheck::selectCases(all, {}, opcheck::SizeClass::Small)) small.insert(c.op);
  CHECK(small == ops);
  CHECK_THROWS_WITH_AS(opcheck::selectCases(all, {"warp", "noSuchOp"}, opcheck::SizeClass::Full),
                       doctest::Contains("warpHorizontal"), std::invalid_argument);
  const auto two = opcheck::selectCases(all, {"warpHorizontal", "Conv3dTiled"}, opcheck::SizeClass::Full);
  std::set<std::string> twoOps;
  for (const auto& c : two) twoOps.insert(c.op);
  CHECK(twoOps == std::set<std::string>{"warpHorizontal", "Conv3dTiled"});
}

TEST_CASE("a case's inputs depend on its name and the seed, not on the cases run before it") {
  // The case draws a random value and reports it as its error.
  auto draw = [](const std::string& name) {
    return opcheck::OpCase{"probe", name, [](ocl::Runtime&, std::mt19937& rng) {
                             opcheck::CaseResult r;
                             r.maxError = std::uniform_real_distribution<double>(0, 1)(rng);
                             return r;
                           }};
  };
  auto& rt = test::runtime();
  const double a = opcheck::runCase(draw("a"), rt, 1).result.maxError;
  opcheck::runCase(draw("b"), rt, 1);
  CHECK(opcheck::runCase(draw("a"), rt, 1).result.maxError == a);
  CHECK(opcheck::runCase(draw("b"), rt, 1).result.maxError != a);
  CHECK(opcheck::runCase(draw("a"), rt, 2).result.maxError != a);
}
