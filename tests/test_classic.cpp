// The weight-free per-frame stereo (SGBM) and flow (DIS) on scenes with known answers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "video/classic/dis_flow.h"
#include "video/classic/sgbm.h"

using namespace bidacl;

namespace {

// A smooth random texture, sampled with an offset: value(x + dx, y + dy).
struct Texture {
  int w, h;
  std::vector<float> v;
  Texture(int w_, int h_, unsigned seed) : w(w_), h(h_), v(static_cast<size_t>(w_) * h_) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.f, 255.f);
    std::vector<float> raw(v.size());
    for (auto& r : raw) r = u(rng);
    for (int y = 0; y < h; ++y)  // a 3×3 box blur keeps matching well posed
      for (int x = 0; x < w; ++x) {
        float s = 0;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int yy = std::clamp(y + dy, 0, h - 1), xx = std::clamp(x + dx, 0, w - 1);
            s += raw[static_cast<size_t>(yy) * w + xx];
            ++n;
          }
        v[static_cast<size_t>(y) * w + x] = s / n;
      }
  }
  ref::HostTensor crop(int x0, int y0, int cw, int ch) const {
    ref::HostTensor t({3, ch, cw});
    for (int c = 0; c < 3; ++c)
      for (int y = 0; y < ch; ++y)
        for (int x = 0; x < cw; ++x)
          t.data[(static_cast<size_t>(c) * ch + y) * cw + x] = v[static_cast<size_t>(y + y0) * w + x + x0];
    return t;
  }
};

float median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("SGBM recovers a constant disparity of a textured plane") {
  const int w = 160, h = 64, d = 7;
  Texture tex(w + 16, h, 3);
  // left(x) = T(x), right(x) = T(x + d): a point at x in the left image is at x − d in the right.
  const auto left = tex.crop(0, 0, w, h), right = tex.crop(d, 0, w, h);
  const auto r = classic::sgbm(left, right);
  CHECK(classic::sgbmDisparityRange(w) == 48);
  // Over columns [x0, x1) away from the top and bottom: the share SGBM matched and the
  // median of what it matched.
  auto matched = [&](int x0, int x1) {
    std::vector<float> values;
    int total = 0;
    for (int y = 8; y < h - 8; ++y)
      for (int x = x0; x < x1; ++x, ++total) {
        const size_t i = static_cast<size_t>(y) * w + x;
        if (r.valid.data[i] > 0.5f) values.push_back(r.disparity.data[i]);
      }
    return std::make_pair(static_cast<double>(values.size()) / total, median(values));
  };
  const auto [interiorShare, interior] = matched(56, w - 8);
  CHECK(interiorShare > 0.9);
  CHECK(interior == doctest::Approx(d).epsilon(0.02));
  // The left border: a pixel at x ≥ d has its match in the right image, inside the
  // search range (48) or not; one at x < d has none.
  const auto [borderShare, border] = matched(d + 4, 48);
  CHECK(borderShare > 0.9);
  CHECK(border == doctest::Approx(d).epsilon(0.02));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < d; ++x) CHECK(r.disparity.data[static_cast<size_t>(y) * w + x] <= x);
}

TEST_CASE("SGBM refuses mismatched or non-RGB inputs") {
  Texture tex(64, 32, 1);
  CHECK_THROWS_WITH_AS(classic::sgbm(tex.crop(0, 0, 32, 16), tex.crop(0, 0, 30, 16)), doctest::Contains("differ"),
                       std::invalid_argument);
  CHECK_THROWS_AS(classic::sgbm(ref::HostTensor({1, 8, 8}), ref::HostTensor({1, 8, 8})), std::invalid_argument);
  CHECK_THROWS_WITH_AS(classic::sgbm(tex.crop(0, 0, 6, 4), tex.crop(0, 0, 6, 4)), doctest::Contains("is too small"),
                       std::invalid_argument);
}

TEST_CASE("invalid pixels take the farther of their row neighbours") {
  ref::HostTensor d({1, 3, 6}, std::vector<float>{5, 0, 0, 9, 9, 0,   //
                                                  0, 0, 0, 0, 0, 0,   //
                                                  0, 3, 3, 0, 2, 2});
  ref::HostTensor v({1, 3, 6}, std::vector<float>{1, 0, 0, 1, 1, 0,   //
                                                  0, 0, 0, 0, 0, 0,   //
                                                  0, 1, 1, 0, 1, 1});
  const auto f = classic::fillInvalid(d, v);
  CHECK(f.data == std::vector<float>{5, 5, 5, 9, 9, 9,  //
                                     5, 5, 5, 9, 9, 9,  //
                                     3, 3, 3, 2, 2, 2});
  CHECK(classic::fillInvalid(ref::HostTensor({1, 2, 2}), ref::HostTensor({1, 2, 2})).data == std::vector<float>(4, 0.f));
}

TEST_CASE("DIS flow recovers a translation in both directions") {
  const int w = 128, h = 96, dx = 3, dy = 2;
  Texture tex(w + 8, h + 8, 5);
  // b(p) = a(p − (dx, dy)): content moves by (+dx, +dy) from a to b.
  const auto a = tex.crop(4, 4, w, h), b = tex.crop(4 - dx, 4 - dy, w, h);
  const auto fab = classic::disFlow(a, b), fba = classic::disFlow(b, a);
  std::vector<float> u, v, ub, vb;
  for (int y = 16; y < h - 16; ++y)
    for (int x = 16; x < w - 16; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x, plane = static_cast<size_t>(w) * h;
      u.push_back(fab.data[i]);
      v.push_back(fab.data[plane + i]);
      ub.push_back(fba.data[i]);
      vb.push_back(fba.data[plane + i]);
    }
  CHECK(median(u) == doctest::Approx(dx).epsilon(0.05));
  CHECK(median(v) == doctest::Approx(dy).epsilon(0.05));
  CHECK(median(ub) == doctest::Approx(-dx).epsilon(0.05));
  CHECK(median(vb) == doctest::Approx(-dy).epsilon(0.05));
}
