#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/correlation.h"
#include "net/ops/warp.h"
#include "net/reference/correlation.h"

namespace bidacl::opcheck {
namespace {

// Feature maps with the spread of the networks' encoder outputs (std ≈ 1.4, as the
// golden fnet maps), so sums over 256 channels have realistic magnitudes.
Arg features(ocl::Shape s) { return input(std::move(s), -2.5f, 2.5f); }

Arg flowOf(ocl::Shape s) {
  return derived([s](std::mt19937& rng, const Hosts&) { return awkwardFlow(rng, s); });
}

const char* windowName(ops::CorrWindow w) { return w == ops::CorrWindow::Row1x9 ? "1x9" : "3x3"; }

// Items [n0, n0 + n) of t.
HostTensor items(const HostTensor& t, int64_t n0, int64_t n) {
  ocl::Shape s = t.shape;
  s[0] = n;
  const int64_t per = t.count() / t.dim(0);
  return HostTensor(s, std::vector<float>(t.data.begin() + n0 * per, t.data.begin() + (n0 + n) * per));
}

// A pyramid's levels as the first outputs of a case (see produced()).
constexpr int kLevels = 4;
void appendLevels(std::vector<Arg>& outputs) {
  for (int i = 0; i < kLevels; ++i) outputs.push_back(produced());
}
template <class Pyramid>
void assignLevels(DeviceIo& io, const Pyramid& pyr) {
  for (int i = 0; i < kLevels; ++i) io.out[i] = pyr.levels.at(i);
}

OpCase localCorrelation(const std::string& name, const ocl::Shape& l, const ocl::Shape& r, ops::CorrWindow window,
                        bool small) {
  const ocl::Shape os = {l[0], 9 * (r[0] / l[0]), l[2], l[3]};
  return {"localCorrelation", name, {features(l), features(r)}, {output(os)},
          [window](DeviceIo& io) { ops::localCorrelation(io.q, io.in[0], io.in[1], io.out[0], window); },
          [window](const Hosts& h) { return Hosts{ref::localCorrelation(h[0], h[1], window)}; }, small};
}

OpCase warpLocalCorrelation(const std::string& name, const ocl::Shape& l, const ocl::Shape& r, Arg disparity,
                            ops::CorrWindow window, bool small) {
  const ocl::Shape os = {l[0], 9 * (r[0] / l[0]), l[2], l[3]};
  return {"warpLocalCorrelation", name, {features(l), features(r), std::move(disparity)}, {output(os)},
          [window](DeviceIo& io) { ops::warpLocalCorrelation(io.q, io.in[0], io.in[1], io.in[2], io.out[0], window); },
          [window](const Hosts& h) { return Hosts{ref::warpLocalCorrelation(h[0], h[1], h[2], window)}; }, small};
}

void addLocalCases(std::vector<OpCase>& cases) {
  struct Size {
    ocl::Shape left;
    int64_t maps;
  };
  // Rows shorter than, equal to and longer than a vector block of 16 pixels.
  const std::vector<Size> sizes = {
      {{1, 1, 1, 1}, 1}, {{2, 3, 5, 7}, 3}, {{1, 5, 9, 16}, 1}, {{1, 2, 4, 37}, 2}, {{2, 256, 5, 40}, 3}};
  for (auto window : {ops::CorrWindow::Row1x9, ops::CorrWindow::Box3x3})
    for (const auto& s : sizes) {
      const std::string name = ocl::shapeString(s.left) + " x" + std::to_string(s.maps) + " " + windowName(window);
      const ocl::Shape rs = {s.left[0] * s.maps, s.left[1], s.left[2], s.left[3]};
      cases.push_back(localCorrelation(name, s.left, rs, window, s.left[1] < 100));
      for (int64_t dc : {1, 2})
        cases.push_back(warpLocalCorrelation(name + " disp channels " + std::to_string(dc), s.left, rs,
                                             flowOf({s.left[0], dc, s.left[2], s.left[3]}), window, s.left[1] < 100));
    }
  // Smooth disparities over rows of several 16-pixel blocks: the fused op's shifted-load
  // sampling path (the awkward disparities above take its per-lane path).
  for (auto window : {ops::CorrWindow::Row1x9, ops::CorrWindow::Box3x3})
    cases.push_back(warpLocalCorrelation(
        std::string("smooth disparity ") + windowName(window), {2, 24, 5, 70}, {4, 24, 5, 70},
        derived([](std::mt19937& rng, const Hosts&) { return smoothField(rng, {2, 1, 5, 70}, 25.f, 0.1f, 0.3f); }),
        window, window == ops::CorrWindow::Row1x9));
  // The fused op and its two-pass form on the device (warpHorizontal + localCorrelation),
  // both against the reference, all tensors views: left = channels 2.. of a wider map,
  // out = channels 27..53 of 60.
  const ocl::Shape rs = {6, 64, 7, 19}, os = {2, 27, 7, 19};
  cases.push_back({"warpLocalCorrelation", "views, equals warpHorizontal + localCorrelation",
                   {features({2, 64, 7, 19}).view(2, 4), features(rs), flowOf({2, 2, 7, 19}).view(1, 0)},
                   {output(os).view(27, 6), output(os)},
                   [rs](DeviceIo& io) {
                     ops::warpLocalCorrelation(io.q, io.in[0], io.in[1], io.in[2], io.out[0], ops::CorrWindow::Box3x3);
                     ocl::Tensor sampled(io.rt, rs);
                     ops::warpHorizontal(io.q, io.in[1], io.in[2], sampled);
                     ops::localCorrelation(io.q, io.in[0], sampled, io.out[1], ops::CorrWindow::Box3x3);
                   },
                   [](const Hosts& h) {
                     const auto expect = ref::warpLocalCorrelation(h[0], h[1], h[2], ops::CorrWindow::Box3x3);
                     return Hosts{expect, expect};
                   }});
}

void addPyramidCases(std::vector<OpCase>& cases) {
  // f1 and f2 sizes (N, C, H, W); f2 must keep ≥ 1 pixel at level 3.
  struct Size {
    ocl::Shape f1, f2;
  };
  const std::vector<Size> sizes = {{{1, 1, 8, 8}, {1, 1, 8, 8}},
                                   {{2, 3, 9, 11}, {2, 3, 9, 11}},
                                   {{1, 21, 5, 7}, {1, 21, 17, 19}},
                                   {{2, 256, 7, 10}, {2, 256, 9, 8}},
                                   // Rows of several 16-pixel blocks, the last one overlapping.
                                   {{1, 8, 4, 37}, {1, 8, 12, 40}}};
  for (const auto& s : sizes) {
    const std::string name = ocl::shapeString(s.f1) + " x " + ocl::shapeString(s.f2);
    const ocl::Shape os = {s.f1[0], 324, s.f1[2], s.f1[3]};
    // The levels, the lookup into them and the volume-free lookup on the same inputs.
    std::vector<Arg> outputs;
    appendLevels(outputs);
    outputs.push_back(output(os).view(3, 3));
    outputs.push_back(output(os).view(3, 3));
    for (bool seaRaft : {false, true})
      cases.push_back({"corrLookup", name + (seaRaft ? " stored and on the fly vs SEA-RAFT" : " stored and on the fly vs RAFT"),
                       {features(s.f1), features(s.f2), flowOf({s.f1[0], 2, s.f1[2], s.f1[3]})}, outputs,
                       [](DeviceIo& io) {
                         const auto pyr = ops::allPairsPyramid(io.q, io.in[0], io.in[1], kLevels);
                         assignLevels(io, pyr);
                         ops::corrLookup(io.q, pyr, io.in[2], io.out[kLevels]);
                         ops::corrLookup(io.q, ops::corrFeatures(io.q, io.in[0], io.in[1], kLevels), io.in[2],
                                         io.out[kLevels + 1]);
                       },
                       [seaRaft](const Hosts& h) {
                         Hosts out = seaRaft ? ref::seaRaftPyramid(h[0], h[1], kLevels) : ref::raftPyramid(h[0], h[1], kLevels);
                         const auto lookup = ref::corrLookup(out, h[2], h[0].dim(2), h[0].dim(3));
                         out.push_back(lookup);
                         out.push_back(lookup);
                         return out;
                       }});
  }
  // The encoders run on both images as one batch: f1 and f2 are item views of one
  // tensor, here additionally channel views of a wider one.
  cases.push_back({"corrLookup", "f1, f2 views of one batched feature map",
                   {features({4, 7, 6, 11}).view(1, 1), flowOf({2, 2, 6, 11})},
                   {output({2, 243, 6, 11}).view(0, 81), output({2, 243, 6, 11}).view(0, 81)},
                   [](DeviceIo& io) {
                     const ocl::Tensor f1 = io.in[0].items(0, 2), f2 = io.in[0].items(2, 2);
                     ops::corrLookup(io.q, ops::allPairsPyramid(io.q, f1, f2, 3), io.in[1], io.out[0]);
                     ops::corrLookup(io.q, ops::corrFeatures(io.q, f1, f2, 3), io.in[1], io.out[1]);
                   },
                   [](const Hosts& h) {
                     const auto expect = ref::corrLookup(ref::raftPyramid(items(h[0], 0, 2), items(h[0], 2, 2), 3), h[1], 6, 11);
                     return Hosts{expect, expect};
                   },
                   true});
  cases.push_back({"rowLookup", "left, right views of one batched feature map",
                   {features({2, 5, 4, 19}).view(2, 1), flowOf({1, 1, 4, 19})}, {output({1, 36, 4, 19})},
                   [](DeviceIo& io) {
                     ops::rowLookup(io.q, ops::rowPyramid(io.q, io.in[0].items(0, 1), io.in[0].items(1, 1), kLevels),
                                    io.in[1], io.out[0]);
                   },
                   [](const Hosts& h) {
                     return Hosts{ref::rowLookup(ref::rowPyramid(items(h[0], 0, 1), items(h[0], 1, 1), kLevels), h[1])};
                   },
                   true});
  struct RowSize {
    ocl::Shape left;
    int64_t w2;
  };
  const std::vector<RowSize> rows = {{{1, 1, 1, 8}, 8}, {{2, 3, 5, 17}, 17}, {{1, 2, 3, 9}, 23}, {{2, 256, 3, 21}, 21}};
  for (const auto& s : rows) {
    std::vector<Arg> outputs;
    appendLevels(outputs);
    outputs.push_back(output({s.left[0], 36, s.left[2], s.left[3]}).view(1, 3));
    // A vertical flow channel the lookup must ignore.
    cases.push_back({"rowLookup", ocl::shapeString(s.left) + " x2 " + std::to_string(s.w2),
                     {features(s.left), features({s.left[0], s.left[1], s.left[2], s.w2}),
                      flowOf({s.left[0], 2, s.left[2], s.left[3]})},
                     outputs,
                     [](DeviceIo& io) {
                       const auto pyr = ops::rowPyramid(io.q, io.in[0], io.in[1], kLevels);
                       assignLevels(io, pyr);
                       ops::rowLookup(io.q, pyr, io.in[2], io.out[kLevels]);
                     },
                     [](const Hosts& h) {
                       Hosts out = ref::rowPyramid(h[0], h[1], kLevels);
                       out.push_back(ref::rowLookup(out, h[2]));
                       return out;
                     },
                     s.left[1] == 2});
  }
}

// The networks' sizes (perf mode). TFCL: 256 channels, 3 right maps, T = 4, 27 output
// channels, smooth disparities of 5..25 px.
void addTfclNetworkCases(std::vector<OpCase>& cases) {
  for (auto [h, w] : {std::pair<int64_t, int64_t>{32, 64}, {180, 320}}) {
    const ocl::Shape l = {4, 256, h, w}, r = {12, 256, h, w}, d = {4, 2, h, w};
    const std::string at = " TFCL at " + std::to_string(h) + "x" + std::to_string(w);
    for (auto window : {ops::CorrWindow::Row1x9, ops::CorrWindow::Box3x3}) {
      cases.push_back(atNetworkSize(localCorrelation(windowName(window) + at, l, r, window, false)));
      cases.push_back(atNetworkSize(warpLocalCorrelation(
          windowName(window) + at, l, r, derived([d](std::mt19937& rng, const Hosts&) { return smoothField(rng, d, 10.f, 0.005f, 0.f, -15.f); }),
          window, false)));
    }
  }
}

// Two perf cases: one that builds what `make` builds (a pyramid, a feature pyramid) and
// one that looks up (`lookup`) into what its first launch built.
template <class Make, class Lookup>
void addBuildAndLookup(std::vector<OpCase>& cases, const std::string& op, const std::string& built, const std::string& at,
                       const std::vector<Arg>& in, int64_t channels, Make make, Lookup lookup, Work buildWork,
                       Work lookupWork) {
  const ocl::Shape os = {in[0].shape[0], channels, in[0].shape[2], in[0].shape[3]};
  cases.push_back(atNetworkSize({op, built + at, in, {}, [make](DeviceIo& io) { make(io); }, {}}, buildWork));
  cases.push_back(atNetworkSize({op, "lookup into the " + built + at, in, {output(os)},
                                 [make, lookup](DeviceIo& io) {
                                   using Built = decltype(make(io));
                                   if (!io.cache.has_value()) io.cache = make(io);
                                   lookup(io, std::any_cast<Built&>(io.cache));
                                 },
                                 {}},
                                lookupWork));
}

// RAFT's all-pairs correlation (256 channels at 1/8) and RAFT-Stereo's row correlation
// (256 channels at 1/4): 4 levels, radius 4. Bytes: the features read, the levels written;
// a lookup's flow read, output written, and its taps' reads (4 per sample).
void addPyramidNetworkCases(std::vector<OpCase>& cases) {
  const auto corrLookup = [](DeviceIo& io, const auto& built) { ops::corrLookup(io.q, built, io.in[2], io.out[0]); };
  for (auto [h, w] : {std::pair<int64_t, int64_t>{16, 32}, {90, 160}}) {
    const double hw = double(h) * w, featureBytes = 2 * 4.0 * 256 * hw;
    const std::string at = " at " + std::to_string(h) + "x" + std::to_string(w);
    const std::vector<Arg> in = {features({1, 256, h, w}), features({1, 256, h, w}), input({1, 2, h, w}, -4, 4)};
    const Work lookup = {0, 4.0 * (2 + 324 + 4 * 324) * hw};
    addBuildAndLookup(
        cases, "corrLookup", "pyramid", at, in, 324,
        [](DeviceIo& io) { return ops::allPairsPyramid(io.q, io.in[0], io.in[1], kLevels); }, corrLookup,
        {2.0 * 256 * hw * hw, featureBytes + 4.0 * hw * hw * (1 + 1 / 4. + 1 / 16. + 1 / 64.)}, lookup);
    addBuildAndLookup(
        cases, "corrLookup", "feature pyramid", at, in, 324,
        [](DeviceIo& io) { return ops::corrFeatures(io.q, io.in[0], io.in[1], kLevels); }, corrLookup,
        {0, 2 * featureBytes}, {0, lookup.bytes + 4.0 * 256 * hw * (1 + 4 / 3.)});
  }
  for (auto [h, w] : {std::pair<int64_t, int64_t>{32, 64}, {180, 320}}) {
    const double hw = double(h) * w;
    const std::string at = " at " + std::to_string(h) + "x" + std::to_string(w);
    const std::vector<Arg> in = {features({1, 256, h, w}), features({1, 256, h, w}), input({1, 2, h, w}, -40, 0)};
    addBuildAndLookup(
        cases, "rowLookup", "row pyramid", at, in, 36,
        [](DeviceIo& io) { return ops::rowPyramid(io.q, io.in[0], io.in[1], kLevels); },
        [](DeviceIo& io, const ops::RowCorrPyramid& p) { ops::rowLookup(io.q, p, io.in[2], io.out[0]); },
        {2.0 * 256 * hw * w, 2 * 4.0 * 256 * hw + 4.0 * hw * w * (1 + 1 / 2. + 1 / 4. + 1 / 8.)},
        {0, 4.0 * (2 + 36 + 2 * 36) * hw});
  }
}

}  // namespace

std::vector<OpCase> correlationCases() {
  std::vector<OpCase> cases;
  addLocalCases(cases);
  addPyramidCases(cases);
  addTfclNetworkCases(cases);
  addPyramidNetworkCases(cases);
  return cases;
}

}  // namespace bidacl::opcheck
