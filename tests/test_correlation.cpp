// Correlation ops: what they refuse (shapes, sizes too small for the pyramid).
#include <doctest/doctest.h>

#include "net/ops/correlation.h"
#include "tests/support.h"

using namespace bidacl;
using ops::CorrWindow;

namespace {

// What every lookup refuses, given a pyramid it accepts `flow` and `out` for: flows of
// other queries, an out of another channel count, an empty pyramid.
template <class Pyramid, class Lookup>
void checkLookupRefusals(Lookup lookup, const Pyramid& pyramid, const ocl::Tensor& flow, const ocl::Tensor& out,
                         const std::vector<ocl::Shape>& badFlows, const ocl::Shape& badOut, const std::string& source,
                         const std::string& empty) {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  CHECK_NOTHROW(lookup(q, pyramid, flow, out));
  for (const auto& shape : badFlows)
    CHECK_THROWS_WITH_AS(lookup(q, pyramid, ocl::Tensor(rt, shape), out),
                         doctest::Contains(("does not match " + source).c_str()), std::invalid_argument);
  CHECK_THROWS_WITH_AS(lookup(q, pyramid, flow, ocl::Tensor(rt, badOut)),
                       doctest::Contains((std::to_string(out.dim(1)) + " channels").c_str()), std::invalid_argument);
  CHECK_THROWS_WITH_AS(lookup(q, Pyramid{}, flow, out), doctest::Contains(empty.c_str()), std::invalid_argument);
  q.finish();
}

// The lookups as callables (corrLookup has an overload per pyramid kind).
const auto corrLookup = [](auto&&... args) { return ops::corrLookup(args...); };
const auto rowLookup = [](auto&&... args) { return ops::rowLookup(args...); };

}  // namespace

TEST_CASE("local correlation rejects mismatched shapes") {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  ocl::Tensor l(rt, {2, 4, 5, 7}), r(rt, {6, 4, 5, 7}), d(rt, {2, 1, 5, 7}), out(rt, {2, 27, 5, 7});
  CHECK_NOTHROW(ops::localCorrelation(q, l, r, out, CorrWindow::Row1x9));
  CHECK_THROWS_WITH_AS(ops::localCorrelation(q, l, ocl::Tensor(rt, {5, 4, 5, 7}), out, CorrWindow::Row1x9),
                       doctest::Contains("not a multiple"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::localCorrelation(q, l, ocl::Tensor(rt, {6, 3, 5, 7}), out, CorrWindow::Box3x3),
                       doctest::Contains("left and right differ"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::localCorrelation(q, l, r, ocl::Tensor(rt, {2, 9, 5, 7}), CorrWindow::Box3x3),
                       doctest::Contains("must be (2,27,5,7)"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::localCorrelation(q, l, r, r.reshaped({2, 3, 4, 35}), CorrWindow::Box3x3),
                       doctest::Contains("must be"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::warpLocalCorrelation(q, l, r, ocl::Tensor(rt, {2, 3, 5, 7}), out, CorrWindow::Row1x9),
                       doctest::Contains("disp"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::warpLocalCorrelation(q, l, r, ocl::Tensor(rt, {6, 1, 5, 7}), out, CorrWindow::Row1x9),
                       doctest::Contains("disp"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::warpLocalCorrelation(q, l, r, d, ocl::Tensor(), CorrWindow::Row1x9),
                       doctest::Contains("empty"), std::invalid_argument);
  ocl::Tensor wide(rt, {2, 31, 5, 7});
  CHECK_THROWS_WITH_AS(ops::localCorrelation(q, wide.channels(0, 4), r, wide.channels(2, 27), CorrWindow::Row1x9),
                       doctest::Contains("overlaps"), std::invalid_argument);
}

TEST_CASE("all-pairs pyramid and lookup reject bad shapes") {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  ocl::Tensor f1(rt, {1, 8, 6, 9}), f2(rt, {1, 8, 8, 16});
  CHECK_THROWS_WITH_AS(ops::allPairsPyramid(q, f1, ocl::Tensor(rt, {1, 7, 8, 16}), 4),
                       doctest::Contains("differ in batch or channels"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::allPairsPyramid(q, f1, ocl::Tensor(rt, {1, 8, 7, 16}), 4),
                       doctest::Contains("f2 height 7 is too small for 4 levels"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::allPairsPyramid(q, f1, f2, 0), doctest::Contains("levels must be"), std::invalid_argument);
  const auto pyr = ops::allPairsPyramid(q, f1, f2, 4);
  REQUIRE(pyr.levels.size() == 4);
  CHECK(pyr.levels[3].shape() == ocl::Shape{1, 54, 1, 2});
  checkLookupRefusals(corrLookup, pyr, ocl::Tensor(rt, {1, 2, 6, 9}), ocl::Tensor(rt, {1, 324, 6, 9}),
                      {{1, 2, 6, 8}, {1, 1, 6, 9}, {2, 2, 6, 9}}, {1, 81, 6, 9}, "the pyramid's", "empty pyramid");
}

TEST_CASE("row pyramid and lookup reject bad shapes") {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  ocl::Tensor l(rt, {2, 8, 3, 10}), r(rt, {2, 8, 3, 12});
  CHECK_THROWS_WITH_AS(ops::rowPyramid(q, l, ocl::Tensor(rt, {2, 8, 4, 12}), 4),
                       doctest::Contains("differ in batch, channels or rows"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::rowPyramid(q, l, ocl::Tensor(rt, {2, 8, 3, 7}), 4),
                       doctest::Contains("right width 7 is too small"), std::invalid_argument);
  const auto pyr = ops::rowPyramid(q, l, r, 4);
  REQUIRE(pyr.levels.size() == 4);
  CHECK(pyr.levels[3].shape() == ocl::Shape{2, 3, 10, 1});
  // A disparity (1 channel) serves as well as a flow (2).
  CHECK_NOTHROW(ops::rowLookup(q, pyr, ocl::Tensor(rt, {2, 2, 3, 10}), ocl::Tensor(rt, {2, 36, 3, 10})));
  checkLookupRefusals(rowLookup, pyr, ocl::Tensor(rt, {2, 1, 3, 10}), ocl::Tensor(rt, {2, 36, 3, 10}),
                      {{2, 3, 3, 10}, {2, 1, 3, 9}, {1, 1, 3, 10}}, {2, 36, 3, 9}, "the pyramid's", "empty pyramid");
}

TEST_CASE("volume-free features and lookup reject bad shapes") {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  ocl::Tensor f1(rt, {1, 8, 6, 9}), f2(rt, {1, 8, 8, 16});
  CHECK_THROWS_WITH_AS(ops::corrFeatures(q, f1, ocl::Tensor(rt, {2, 8, 8, 16}), 4),
                       doctest::Contains("differ in batch or channels"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(ops::corrFeatures(q, f1, ocl::Tensor(rt, {1, 8, 8, 7}), 4),
                       doctest::Contains("f2 width 7 is too small"), std::invalid_argument);
  const auto features = ops::corrFeatures(q, f1, f2, 4);
  REQUIRE(features.f2.size() == 4);
  CHECK(features.f1.shape() == ocl::Shape{1, 6, 9, 8});
  CHECK(features.f2[3].shape() == ocl::Shape{1, 1, 2, 8});
  checkLookupRefusals(corrLookup, features, ocl::Tensor(rt, {1, 2, 6, 9}), ocl::Tensor(rt, {1, 324, 6, 9}),
                      {{1, 2, 5, 9}, {1, 1, 6, 9}}, {1, 323, 6, 9}, "the features'", "empty feature pyramid");
}
