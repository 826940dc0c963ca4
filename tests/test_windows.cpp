// The release's window and keep rules for long videos (docs/release-conventions.md#stabilizer-windows,
// #bidastereo-windows).
#include <doctest/doctest.h>

#include <cstddef>
#include <stdexcept>

#include "net/windows.h"

using namespace bidacl::net;

namespace {
// (first, last) video frame each window emits.
std::vector<std::pair<int, int>> ranges(const WindowPlan& p) {
  std::vector<std::pair<int, int>> r;
  for (const auto& w : p.windows)
    if (!w.emit.empty()) r.push_back({w.emit.front(), w.emit.back()});
  return r;
}
}  // namespace

TEST_CASE("stabilizer windows: the release's examples") {
  // docs/release-conventions.md#stabilizer-windows, K = 50: frames 0–36 from the first window, 37–61 from the second.
  auto p = stabilizerWindows(200, 50);
  auto r = ranges(p);
  REQUIRE(r.size() >= 2);
  CHECK(r[0] == std::make_pair(0, 36));
  CHECK(r[1] == std::make_pair(37, 61));
  CHECK(p.windows[1].start == 25);
  CHECK(p.windows[1].local.front() == 12);
  // golden/stabilizer_windows: T = 9, K = 4.
  p = stabilizerWindows(9, 4);
  r = ranges(p);
  CHECK(r == std::vector<std::pair<int, int>>{{0, 2}, {3, 4}, {5, 6}, {7, 8}});
  CHECK(p.windows.back().start == 6);
  CHECK(p.windows.back().length == 3);
  CHECK(p.windows.back().local == std::vector<int>{1, 2});
  // One pass when the video fits.
  p = stabilizerWindows(50, 50);
  CHECK(p.windows.size() == 1);
  CHECK(p.windows[0].length == 50);
}

TEST_CASE("stabilizer windows: the release's duplicated frame is emitted once") {
  // T = 6, K = 4: the release emits 0,1,2 | 3,4 | 4,5 (pass-through) = 7 frames.
  const auto p = stabilizerWindows(6, 4);
  REQUIRE(p.windows.size() == 3);
  CHECK_FALSE(p.windows[2].run);
  CHECK(p.windows[2].emit == std::vector<int>{5});
  CHECK(ranges(p) == std::vector<std::pair<int, int>>{{0, 2}, {3, 4}, {5, 5}});
}

TEST_CASE("BiDAStereo windows: the release's examples") {
  // docs/release-conventions.md#bidastereo-windows, K = 20: frames 0–14, 15–24, 25–34, …
  auto p = bidastereoWindows(100, 20);
  auto r = ranges(p);
  CHECK(r[0] == std::make_pair(0, 14));
  CHECK(r[1] == std::make_pair(15, 24));
  CHECK(r[2] == std::make_pair(25, 34));
  // golden/bidastereo_windows: T = 9, K = 4: (9 − 4) mod 2 = 1, so frame 8 is appended
  // once more and the last full window is [6, 10).
  p = bidastereoWindows(9, 4);
  CHECK(p.extendedFrames == 10);
  r = ranges(p);
  CHECK(r == std::vector<std::pair<int, int>>{{0, 2}, {3, 4}, {5, 6}, {7, 8}});
  CHECK(p.windows.back().start == 6);
  CHECK(p.windows.back().length == 4);
  p = bidastereoWindows(10, 4);
  CHECK(p.extendedFrames == 10);
}

TEST_CASE("every frame is emitted exactly once, from a window that contains it") {
  for (int K = 2; K <= 24; ++K)
    for (int T = 1; T <= 80; ++T)
      for (int which = 0; which < 2; ++which) {
        CAPTURE(K);
        CAPTURE(T);
        CAPTURE(which);
        const auto p = which ? bidastereoWindows(T, K) : stabilizerWindows(T, K);
        std::vector<int> seen(T, 0);
        for (const auto& w : p.windows) {
          CHECK(w.length >= 1);
          CHECK(w.length <= std::max(K, T <= K ? T : K));
          CHECK(w.start + w.length <= p.extendedFrames);
          REQUIRE(w.emit.size() == w.local.size());
          for (std::size_t i = 0; i < w.emit.size(); ++i) {
            CHECK(w.emit[i] == w.start + w.local[i]);
            CHECK(w.local[i] < w.length);
            seen.at(w.emit[i])++;
          }
        }
        for (int f = 0; f < T; ++f) CHECK(seen[f] == 1);
      }
}

TEST_CASE("windows refuse impossible sizes") {
  CHECK_THROWS_AS(stabilizerWindows(0, 4), std::invalid_argument);
  CHECK_THROWS_AS(bidastereoWindows(10, 1), std::invalid_argument);
}
