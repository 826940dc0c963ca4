// The weight-free pipeline: SGBM per frame, DIS flows, the bidirectional alignment filter
// over the graph executor, on a stereo sequence with exact ground truth.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <random>

#include "tests/support.h"
#include "video/metrics/masked_frames.h"
#include "video/metrics/spatial.h"
#include "video/metrics/temporal.h"
#include "video/datasets/synthetic.h"
#include "video/pipeline/classic_pipeline.h"

using namespace bidacl;

namespace {

// A textured background plane at disparity 6 and a textured box at disparity 14 that
// moves right by 2 px a frame, both views rendered exactly, with sensor noise that
// differs per frame and view (what makes per-frame stereo flicker).
class MovingBoxScene : public input::StereoSource {
 public:
  static constexpr int kBack = 6, kFront = 14;
  MovingBoxScene(int frames, int h, int w) : frames_(frames) {
    height_ = h;
    width_ = w;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 255);
    back_.resize(w + 64);
    front_.resize(w + 64);
    rows_.resize(h);
    for (auto& v : back_) v = u(rng);
    for (auto& v : front_) v = u(rng);
    for (auto& v : rows_) v = u(rng);
  }
  int frameCount() const override { return frames_; }
  std::string frameName(int i) const override { return std::to_string(i); }
  int boxLeft(int t) const { return 70 + 2 * t; }
  bool inBox(int t, int x, int y) const { return y >= 12 && y < 44 && x >= boxLeft(t) && x < boxLeft(t) + 50; }
  float groundTruth(int t, int x, int y) const { return inBox(t, x, y) ? kFront : kBack; }

  std::pair<ref::HostTensor, ref::HostTensor> read(int t) override {
    std::mt19937 rng(1000 + t);
    std::normal_distribution<float> noise(0, 5);
    ref::HostTensor l({3, height_, width_}), r({3, height_, width_});
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const float lv = texture(t, x, y, 0), rv = texture(t, x, y, 1);
        for (int c = 0; c < 3; ++c) {
          l.data[(static_cast<size_t>(c) * height_ + y) * width_ + x] = std::clamp(lv + noise(rng), 0.f, 255.f);
          r.data[(static_cast<size_t>(c) * height_ + y) * width_ + x] = std::clamp(rv + noise(rng), 0.f, 255.f);
        }
      }
    return {l, r};
  }

 private:
  // What a view sees at pixel (x, y): the box where it covers the pixel, else the plane.
  // The right view sees a point of disparity d at x − d.
  float texture(int t, int x, int y, int view) const {
    const int xf = view ? x + kFront : x;  // the left-view column of a box point seen here
    if (inBox(t, xf, y)) return 0.5f * (front_[xf - boxLeft(t)] + rows_[(y * 7) % height_]);
    const int xb = view ? x + kBack : x;
    return 0.5f * (back_[xb] + rows_[y]);
  }
  int frames_;
  std::vector<float> back_, front_, rows_;
};

struct Collected {
  std::mutex mutex;
  ref::HostTensor disparity;
  std::vector<int> count;
};

metrics::MetricSet score(const MovingBoxScene& scene, const ref::HostTensor& prediction, int T, int H, int W,
                         bool temporal) {
  ref::HostTensor gt({T, 1, H, W}), valid({T, 1, H, W});
  for (int t = 0; t < T; ++t)
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const size_t i = (static_cast<size_t>(t) * H + y) * W + x;
        gt.data[i] = scene.groundTruth(t, x, y);
        // SGBM cannot match left of its search range.
        valid.data[i] = x >= 64 ? 1.f : 0.f;
      }
  metrics::MaskedFrames frames(prediction, gt, valid, "test");
  return temporal ? metrics::temporalError(frames) : metrics::spatialError(frames);
}

ref::HostTensor runMethod(MovingBoxScene& scene, pipeline::ClassicOptions o, int T, int H, int W,
                          pipeline::RunReport* report = nullptr) {
  Collected c;
  c.disparity = ref::HostTensor({T, 1, H, W});
  c.count.assign(T, 0);
  auto r = pipeline::runClassic(test::runtime(), scene, o, [&](int f, const ref::HostTensor&, const ref::HostTensor& d) {
    std::lock_guard<std::mutex> lock(c.mutex);
    REQUIRE(d.shape == ocl::Shape{1, H, W});
    std::copy(d.data.begin(), d.data.end(), c.disparity.data.begin() + static_cast<size_t>(f) * H * W);
    c.count[f]++;
  });
  for (int f = 0; f < T; ++f) CHECK(c.count[f] == 1);
  if (report) *report = r;
  return c.disparity;
}

}  // namespace

TEST_CASE("the alignment filter reduces SGBM's flicker without hurting its accuracy") {
  const int T = 8, H = 56, W = 192;
  MovingBoxScene scene(T, H, W);
  pipeline::ClassicOptions raw;
  raw.filter = false;
  pipeline::ClassicOptions filtered;
  filtered.chunk = 3;  // several chunks: the forward state carries over, look-ahead overlaps
  filtered.lookahead = 2;
  pipeline::RunReport report;
  const auto a = runMethod(scene, raw, T, H, W), b = runMethod(scene, filtered, T, H, W, &report);
  const double tepeRaw = score(scene, a, T, H, W, true).at("disp_temp_epe_mean");
  const double tepeFilter = score(scene, b, T, H, W, true).at("disp_temp_epe_mean");
  const double epeRaw = score(scene, a, T, H, W, false).at("disp_epe_mean");
  const double epeFilter = score(scene, b, T, H, W, false).at("disp_epe_mean");
  MESSAGE("TEPE raw " << tepeRaw << " filtered " << tepeFilter << "; EPE raw " << epeRaw << " filtered " << epeFilter);
  CHECK(tepeFilter < 0.8 * tepeRaw);
  CHECK(epeFilter <= 1.05 * epeRaw);
  CHECK(report.byKind.at("filter forward").count == T);
  CHECK(report.byKind.at("sgbm").count == T);  // each frame matched once, though chunks overlap
  CHECK(report.byKind.at("flow").count == T - 1);
  CHECK(report.peakDeviceBytes > 0);
}

TEST_CASE("one chunk, many chunks and causal mode agree where their windows agree") {
  const int T = 6, H = 40, W = 160;
  MovingBoxScene scene(T, H, W);
  pipeline::ClassicOptions whole;
  whole.chunk = 100;
  whole.lookahead = 0;
  pipeline::ClassicOptions chunked = whole;
  chunked.chunk = 2;
  chunked.lookahead = T;  // every chunk's backward pass reaches the end: same as one pass
  const auto a = runMethod(scene, whole, T, H, W), b = runMethod(scene, chunked, T, H, W);
  double worst = 0;
  for (size_t i = 0; i < a.data.size(); ++i) worst = std::max(worst, std::abs(double(a.data[i]) - b.data[i]));
  CHECK(worst < 1e-4);
  pipeline::ClassicOptions causal = whole;
  causal.causal = true;
  causal.lookahead = 1;
  const auto c = runMethod(scene, causal, T, H, W);
  CHECK(score(scene, c, T, H, W, true).at("disp_temp_epe_mean") > 0);
}

TEST_CASE("chunk k's filter passes share a graph with chunk k+1's SGBM and flows") {
  const int T = 8, H = 40, W = 160;
  MovingBoxScene scene(T, H, W);
  pipeline::ClassicOptions o;
  o.chunk = 3;
  o.lookahead = 2;
  pipeline::RunReport report;
  runMethod(scene, o, T, H, W, &report);
  // Chunks [0, 3) (look-ahead to 5), [3, 6) (to 8), [6, 8). The report lists nodes in
  // graph order: the first graph matches frames 0–4, the second filters chunk 0 and
  // matches frames 5–7, the third filters chunk 1.
  std::vector<std::string> order;
  for (const auto& n : report.nodes) order.push_back(n.name);
  auto at = [&](const std::string& name) {
    const auto it = std::find(order.begin(), order.end(), name);
    REQUIRE(it != order.end());
    return it - order.begin();
  };
  CHECK(at("stereo 4") < at("forward 0"));
  CHECK(at("forward 2") < at("stereo 5"));
  CHECK(at("stereo 7") < at("forward 3"));
  CHECK(at("flow 6") < at("forward 3"));
  // Every frame is matched and every pair's flow computed once across the overlap.
  CHECK(report.byKind.at("sgbm").count == T);
  CHECK(report.byKind.at("flow").count == T - 1);
  CHECK(report.byKind.at("write").count == T);
}

TEST_CASE("the pipeline refuses what it cannot filter") {
  MovingBoxScene one(1, 32, 96);
  pipeline::ClassicOptions o;
  CHECK_THROWS_WITH_AS(pipeline::runClassic(test::runtime(), one, o, [](int, const ref::HostTensor&, const ref::HostTensor&) {}),
                       doctest::Contains("needs at least 2 frames"), std::invalid_argument);
}

TEST_CASE("on a rendered sequence the filter has lower EPE and TEPE than its input, SGBM with holes filled") {
  namespace fs = std::filesystem;
  const test::RenderedDataset data(96, 192, 8, 1, 7);
  const auto seq = datasets::openSyntheticDataset(data.root.string()).front();
  using Stream = datasets::SyntheticSequence::Stream;
  const auto gt = seq.readAll(Stream::Disparity), valid = seq.validDisparity();
  double epe[2], tepe[2];
  for (int filtered = 0; filtered < 2; ++filtered) {
    auto source = input::openDirectories(fs::path(seq.path(Stream::Left, 0)).parent_path().string(),
                                         fs::path(seq.path(Stream::Right, 0)).parent_path().string());
    const int T = source->frameCount(), H = source->height(), W = source->width();
    ref::HostTensor all({T, 1, H, W});
    std::mutex mutex;
    pipeline::ClassicOptions o;
    o.filter = filtered == 1;
    o.fillHoles = true;
    pipeline::runClassic(test::runtime(), *source, o, [&](int f, const ref::HostTensor&, const ref::HostTensor& d) {
      std::lock_guard<std::mutex> lock(mutex);
      std::copy(d.data.begin(), d.data.end(), all.data.begin() + static_cast<size_t>(f) * H * W);
    });
    metrics::MaskedFrames frames(all, gt, valid, "synthetic");
    epe[filtered] = metrics::spatialError(frames).at("disp_epe_mean");
    tepe[filtered] = metrics::temporalError(frames).at("disp_temp_epe_mean");
  }
  MESSAGE("synthetic: TEPE " << tepe[0] << " -> " << tepe[1] << ", EPE " << epe[0] << " -> " << epe[1]);
  CHECK(tepe[1] < 0.85 * tepe[0]);
  CHECK(epe[1] < epe[0]);
}
