// net::Taps: what a forward taps is kept as a copy, parts join in item order, names are
// filtered, and nothing is computed or kept without a caller that asks.
#include <doctest/doctest.h>

#include "net/ops/elementwise.h"
#include "net/taps.h"
#include "tests/network_checks.h"

using namespace bidacl;

namespace {

ocl::Tensor filled(ocl::Queue& q, ocl::Shape shape, float value) {
  ocl::Tensor t(test::runtime(), std::move(shape));
  ops::fill(q, t, value);
  return t;
}

}  // namespace

TEST_CASE("a tap is a copy, taken when tapped") {
  auto& q = test::runtime().queue(0);
  net::Taps taps;
  const net::Tap tap = taps;
  const ocl::Tensor state = filled(q, {1, 2, 3, 3}, 1.f);
  tap(q, "state", state);
  ops::fill(q, state, 5.f);
  const ref::HostTensor kept = test::tapped(q, taps, "state");
  CHECK(kept.shape == ocl::Shape{1, 2, 3, 3});
  CHECK(kept.data == std::vector<float>(18, 1.f));
}

TEST_CASE("parts of a name join along dimension 0 in item order") {
  auto& q = test::runtime().queue(0);
  net::Taps taps;
  const net::Tap tap = taps;
  // A backward recurrence taps its frames last to first; a loop appends its iterations.
  for (int i = 2; i >= 0; --i) tap(q, "frames", i, filled(q, {1, 1, 2, 2}, static_cast<float>(i)));
  tap(q, "iterations", filled(q, {2, 1, 2, 2}, 7.f));
  tap(q, "iterations", filled(q, {1, 1, 2, 2}, 8.f));
  const ref::HostTensor frames = test::tapped(q, taps, "frames");
  REQUIRE(frames.shape == ocl::Shape{3, 1, 2, 2});
  for (int i = 0; i < 3; ++i) CHECK(frames.data[4 * i] == static_cast<float>(i));
  const ref::HostTensor iterations = test::tapped(q, taps, "iterations");
  REQUIRE(iterations.shape == ocl::Shape{3, 1, 2, 2});
  CHECK(iterations.data[4] == 7.f);
  CHECK(iterations.data[8] == 8.f);

  tap(q, "gap", 0, filled(q, {1, 1, 2, 2}, 0.f));
  tap(q, "gap", 2, filled(q, {1, 1, 2, 2}, 0.f));
  CHECK_THROWS_WITH_AS(taps.extract(q, "gap"), doctest::Contains("tap 'gap': a part (1,1,2,2) at item 2"),
                       std::logic_error);
  CHECK_THROWS_AS(tap(q, "gap", 0, filled(q, {1, 1, 2, 2}, 0.f)), std::logic_error);
  CHECK_THROWS_WITH_AS(taps.extract(q, "missing"), "no tensor was tapped as 'missing'", std::out_of_range);
}

TEST_CASE("names are prefixed and suffixed, filtered, and computed only when wanted") {
  auto& q = test::runtime().queue(0);
  net::Taps taps({"update_s16_net_left"});
  const net::Tap tap = net::Tap(taps).prefixed("update_s16_").suffixed("_left");
  int computed = 0;
  const auto compute = [&] {
    ++computed;
    return filled(q, {1, 1, 1, 1}, 3.f);
  };
  tap("net", compute);
  tap("inp", compute);
  net::Tap()("net", compute);
  CHECK(computed == 1);
  CHECK(taps.names() == std::vector<std::string>{"update_s16_net_left"});
  CHECK(test::tapped(q, taps, "update_s16_net_left").data == std::vector<float>{3.f});
}
