// The evaluation metrics (docs/release-conventions.md#metrics): every value the release's eval_batch returns for the
// golden arrays, and hand-worked cases of each metric family.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "tests/support.h"
#include "video/io/npy.h"
#include "video/metrics/align.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/report.h"
#include "video/metrics/ssim.h"

using namespace bidacl;
using metrics::MetricSet;

namespace {

// ---- the golden arrays: from ../shared (.npy) or the committed lossless PNG fixture ----

struct Golden {
  ref::HostTensor left, prediction, groundTruth, valid, flowRgb, flowPredDepth, flowGtDepth;
  double scaleFB = 0;
  int depthFlowCalls = 0;
  std::map<std::string, double> expected;
};

void readExpected(const std::string& path, Golden& g) {
  cv::FileStorage fs(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  REQUIRE_MESSAGE(fs.isOpened(), path);
  g.scaleFB = static_cast<double>(fs["scale_fB"]);
  g.depthFlowCalls = static_cast<int>(fs["tcm_flow_calls"]);
  const cv::FileNode m = fs["metrics"];
  for (auto it = m.begin(); it != m.end(); ++it) g.expected[(*it).name()] = static_cast<double>(*it);
}

Golden readSharedGolden(const std::string& dir) {
  Golden g;
  const auto video = io::readNpy(dir + "/stereo_video.npy").toHostTensor();
  const int64_t T = video.dim(0), plane = 3 * video.dim(3) * video.dim(4);
  g.left = ref::HostTensor({T, 3, video.dim(3), video.dim(4)});
  for (int64_t t = 0; t < T; ++t)
    std::copy_n(video.data.begin() + t * 2 * plane, plane, g.left.data.begin() + t * plane);
  g.prediction = io::readNpy(dir + "/pred_disparity.npy").toHostTensor();
  g.groundTruth = io::readNpy(dir + "/gt_disparity.npy").toHostTensor();
  g.valid = io::readNpy(dir + "/valid_mask.npy").toHostTensor();
  g.flowRgb = io::readNpy(dir + "/flow_rgb.npy").toHostTensor();
  g.flowPredDepth = io::readNpy(dir + "/flow_pred_depth.npy").toHostTensor();
  g.flowGtDepth = io::readNpy(dir + "/flow_gt_depth.npy").toHostTensor();
  readExpected(dir + "/metrics.json", g);
  return g;
}

cv::Mat readPng(const std::string& path, int type) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  REQUIRE_MESSAGE(!m.empty(), "cannot read ", path);
  REQUIRE_MESSAGE(m.type() == type, path, " has OpenCV type ", m.type());
  return m;
}

// A float32 array stored by tools/pack_metrics_fixtures.py: 4 byte planes stacked vertically.
ref::HostTensor readFloatPng(const std::string& path, const ocl::Shape& shape) {
  const cv::Mat m = readPng(path, CV_8UC1);
  const int64_t w = shape.back(), rows = ocl::shapeCount(shape) / w;
  REQUIRE(m.cols == w);
  REQUIRE(m.rows == 4 * rows);
  ref::HostTensor t(shape);
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t x = 0; x < w; ++x) {
      uint8_t b[4];
      for (int k = 0; k < 4; ++k) b[k] = m.at<uint8_t>(static_cast<int>(k * rows + r), static_cast<int>(x));
      std::memcpy(&t.data[size_t(r * w + x)], b, 4);
    }
  return t;
}

Golden readFixtureGolden(const std::string& dir) {
  std::map<std::string, ocl::Shape> shapes;
  std::ifstream list(dir + "/shapes.txt");
  REQUIRE(list);
  for (std::string name, dims; list >> name >> dims;) {
    ocl::Shape s;
    std::stringstream ss(dims);
    for (std::string d; std::getline(ss, d, 'x');) s.push_back(std::stoll(d));
    shapes[name] = s;
  }
  Golden g;
  g.groundTruth = readFloatPng(dir + "/gt_disparity.f32.png", shapes.at("gt_disparity"));
  g.prediction = readFloatPng(dir + "/pred_disparity.f32.png", shapes.at("pred_disparity"));
  g.flowRgb = readFloatPng(dir + "/flow_rgb.f32.png", shapes.at("flow_rgb"));
  g.flowPredDepth = readFloatPng(dir + "/flow_pred_depth.f32.png", shapes.at("flow_pred_depth"));
  g.flowGtDepth = readFloatPng(dir + "/flow_gt_depth.f32.png", shapes.at("flow_gt_depth"));
  const int64_t T = g.groundTruth.dim(0), H = g.groundTruth.dim(2), W = g.groundTruth.dim(3);

  const cv::Mat mask = readPng(dir + "/valid_mask.png", CV_8UC1);
  REQUIRE((mask.rows == T * H && mask.cols == W));
  g.valid = ref::HostTensor({T, 1, H, W});
  for (int64_t i = 0; i < g.valid.count(); ++i) g.valid.at(i) = mask.data[i];

  const cv::Mat bgr = readPng(dir + "/left_frames.png", CV_8UC3);
  REQUIRE((bgr.rows == T * H && bgr.cols == W));
  g.left = ref::HostTensor({T, 3, H, W});
  for (int64_t t = 0; t < T; ++t)
    for (int64_t y = 0; y < H; ++y)
      for (int64_t x = 0; x < W; ++x) {
        const auto& p = bgr.at<cv::Vec3b>(static_cast<int>(t * H + y), static_cast<int>(x));
        for (int c = 0; c < 3; ++c) g.left(t, c, y, x) = p[2 - c];
      }
  readExpected(dir + "/metrics.json", g);
  return g;
}

// The release asks RAFT for the TCM flows pair by pair: prediction, then GT.
ref::HostTensor interleaved(const ref::HostTensor& pred, const ref::HostTensor& gt) {
  ref::HostTensor out({2 * pred.dim(0), 2, pred.dim(2), pred.dim(3)});
  const int64_t n = 2 * pred.dim(2) * pred.dim(3);
  for (int64_t t = 0; t < pred.dim(0); ++t) {
    std::copy_n(pred.data.begin() + t * n, n, out.data.begin() + 2 * t * n);
    std::copy_n(gt.data.begin() + t * n, n, out.data.begin() + (2 * t + 1) * n);
  }
  return out;
}

double relErr(double have, double want) {
  return want == 0 ? std::fabs(have) : std::fabs(have - want) / std::fabs(want);
}

// Every expected value within 1e-5 relative (absolute for 0).
void checkGolden(const Golden& g) {
  const ref::HostTensor depthFlows = interleaved(g.flowPredDepth, g.flowGtDepth);
  metrics::ReplayFlowSource imageFlow(g.flowRgb), depthFlow(depthFlows);
  const MetricSet got =
      metrics::evaluateSequence({g.left, g.prediction, g.groundTruth, g.valid, g.scaleFB}, imageFlow, depthFlow);
  CHECK(imageFlow.calls() == g.left.dim(0) - 1);
  CHECK(depthFlow.calls() == g.depthFlowCalls);

  std::vector<std::string> names;
  for (const auto& e : got.entries()) names.push_back(e.first);
  CHECK(names == metrics::releaseMetricNames());
  CHECK(g.expected.size() == names.size());
  double worst = 0;
  std::ostringstream table;
  for (const auto& [name, want] : g.expected) {
    const double have = got.at(name);
    const double err = relErr(have, want);
    CHECK_MESSAGE(err <= 1e-5, name, ": release ", want, ", bidacl ", have);
    table << "  " << name << ": release " << want << ", bidacl " << have << ", relative error " << err << "\n";
    worst = std::max(worst, err);
  }
  MESSAGE("against metrics.json:\n" << table.str() << "  largest relative error " << worst);
}

// ---- hand-made sequences ----

ref::HostTensor filled(ocl::Shape s, const std::function<float(int64_t t, int64_t c, int64_t y, int64_t x)>& f) {
  ref::HostTensor h(std::move(s));
  for (int64_t t = 0; t < h.dim(0); ++t)
    for (int64_t c = 0; c < h.dim(1); ++c)
      for (int64_t y = 0; y < h.dim(2); ++y)
        for (int64_t x = 0; x < h.dim(3); ++x) h(t, c, y, x) = f(t, c, y, x);
  return h;
}

ref::HostTensor ones(ocl::Shape s) {
  return ref::HostTensor(std::move(s), 1.f);
}

// A flow source whose flow is a function of the pixel (channel 0 = x), the same for
// every pair; it records what it was asked.
class FunctionFlow : public metrics::FlowSource {
 public:
  using Field = std::function<float(int64_t c, int64_t y, int64_t x)>;
  explicit FunctionFlow(Field f) : field_(std::move(f)) {}
  ref::HostTensor flow(const ref::HostTensor& from, const ref::HostTensor&) override {
    const auto [lo, hi] = std::minmax_element(from.data.begin(), from.data.end());
    inputRange.emplace_back(*lo, *hi);
    return filled({1, 2, from.dim(2), from.dim(3)},
                  [&](int64_t, int64_t c, int64_t y, int64_t x) { return field_(c, y, x); });
  }
  std::vector<std::pair<float, float>> inputRange;  // min/max of each `from` image

 private:
  Field field_;
};

FunctionFlow constantFlow(float u, float v) {
  return FunctionFlow([u, v](int64_t c, int64_t, int64_t) { return c == 0 ? u : v; });
}

MetricSet evaluate(const ref::HostTensor& left, const ref::HostTensor& pred, const ref::HostTensor& gt,
                   const ref::HostTensor& valid, metrics::FlowSource& flow, double scaleFB = 400) {
  return metrics::evaluateSequence({left, pred, gt, valid, scaleFB}, flow, flow);
}

}  // namespace

TEST_CASE("every metric of the release on the golden arrays (committed fixture)") {
  checkGolden(readFixtureGolden(test::fixturePath("metrics")));
}

TEST_CASE("the committed fixture holds the golden arrays bit for bit, and they reproduce metrics.json") {
  const std::string dir = test::sharedPath("golden/metrics");
  if (dir.empty()) return;
  const Golden shared = readSharedGolden(dir);
  const Golden fixture = readFixtureGolden(test::fixturePath("metrics"));
  const auto same = [](const ref::HostTensor& a, const ref::HostTensor& b) {
    return a.shape == b.shape && std::memcmp(a.data.data(), b.data.data(), a.data.size() * 4) == 0;
  };
  CHECK(same(shared.left, fixture.left));
  CHECK(same(shared.prediction, fixture.prediction));
  CHECK(same(shared.groundTruth, fixture.groundTruth));
  CHECK(same(shared.valid, fixture.valid));
  CHECK(same(shared.flowRgb, fixture.flowRgb));
  CHECK(same(shared.flowPredDepth, fixture.flowPredDepth));
  CHECK(same(shared.flowGtDepth, fixture.flowGtDepth));
  CHECK(shared.expected == fixture.expected);
  checkGolden(shared);
}

TEST_CASE("constant offset: EPE is the offset, TEPE 0; flicker ±a: TEPE 2a; thresholds are strict") {
  const ocl::Shape s = {3, 1, 12, 17};
  const auto gt = filled(s, [](int64_t t, int64_t, int64_t y, int64_t x) { return 8.f + float((x + 2 * y + t) % 7); });
  const auto left = ones({3, 3, 12, 17});
  auto flow = constantFlow(0, 0);

  const auto offset = filled(s, [&](int64_t t, int64_t, int64_t y, int64_t x) { return gt(t, 0, y, x) + 0.75f; });
  const MetricSet a = evaluate(left, offset, gt, ones(s), flow);
  CHECK(a.at("disp_epe_mean") == 0.75);
  CHECK(a.at("disp_epe_bad_0.5px") == 100.0);
  CHECK(a.at("disp_epe_bad_1px") == 0.0);
  CHECK(a.at("disp_temp_epe_mean") == 0.0);
  CHECK(a.at("disp_temp_epe_bad_0.5px") == 0.0);

  for (const float amp : {0.375f, 1.5f}) {
    CAPTURE(amp);
    const auto flicker = filled(s, [&](int64_t t, int64_t, int64_t y, int64_t x) {
      return gt(t, 0, y, x) + (t % 2 ? -amp : amp);
    });
    const MetricSet m = evaluate(left, flicker, gt, ones(s), flow);
    CHECK(m.at("disp_epe_mean") == amp);
    CHECK(m.at("disp_temp_epe_mean") == 2 * amp);
    CHECK(m.at("disp_temp_epe_bad_0.5px") == 100.0);
    // 2a = 0.75 is not > 1; 2a = 3 is > 2 but not > 3.
    CHECK(m.at("disp_temp_epe_bad_1px") == (amp > 1 ? 100.0 : 0.0));
    CHECK(m.at("disp_temp_epe_bad_2px") == (amp > 1 ? 100.0 : 0.0));
    CHECK(m.at("disp_temp_epe_bad_3px") == 0.0);
  }
}

TEST_CASE("masking as the release does it: thresholds, raw-mask weights, NaN, exact pixels") {
  // Pixels: error 1 | NaN GT at a valid pixel (GT becomes 0: e = 5) | NaN GT, invalid |
  // validity 0.7 (e = sqrt(0.7)·|d|) | validity 0.5 (rounds to 0, not > 0.5) | exact
  // prediction | validity 2 (the prediction is multiplied by round(2) = 2: e = sqrt(2·(12 − 10)²)).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> g = {10, nan, nan, 10, 10, 10, 10}, p = {11, 5, 7, 13, 20, 10, 6},
                           v = {1, 1, 0, 0.7f, 0.5f, 1, 2};
  const auto twice = [](std::vector<float> a) {
    a.insert(a.end(), a.begin(), a.end());
    return a;
  };
  const ref::HostTensor gt({2, 1, 1, 7}, twice(g)), pred({2, 1, 1, 7}, twice(p)), valid({2, 1, 1, 7}, twice(v));
  auto flow = constantFlow(0, 0);
  const MetricSet m = evaluate(ones({2, 3, 1, 7}), pred, gt, valid, flow);
  const double e3 = std::sqrt(0.7f * 9.f), e6 = std::sqrt(8.0);
  // Non-zero pooling: 4 non-zero errors per frame (1, 5, e3, e6); the exact pixel does not count.
  CHECK(relErr(m.at("disp_epe_mean"), (1 + 5 + e3 + e6) / 4) < 1e-6);
  CHECK(m.at("disp_epe_bad_0.5px") == doctest::Approx(100.0));
  CHECK(m.at("disp_epe_bad_1px") == doctest::Approx(75.0));
  CHECK(m.at("disp_epe_bad_2px") == doctest::Approx(75.0));
  CHECK(m.at("disp_epe_bad_3px") == doctest::Approx(25.0));
  // Identical frames: no temporal error anywhere.
  CHECK(m.at("disp_temp_epe_mean") == 0.0);
}

TEST_CASE("a NaN prediction, even at an invalid pixel, poisons EPE/TEPE/OPW as in the release; TCC zeroes it") {
  const int64_t H = 6, W = 7;
  const auto gt = ref::HostTensor({2, 1, H, W}, 16.f);
  auto valid = ones({2, 1, H, W});
  valid(1, 0, 3, 3) = 0;
  auto pred = gt;
  pred(1, 0, 3, 3) = std::numeric_limits<float>::quiet_NaN();
  auto flow = constantFlow(0, 0);
  const MetricSet m = evaluate(ref::HostTensor({2, 3, H, W}, 90.f), pred, gt, valid, flow);
  CHECK(std::isnan(m.at("disp_epe_mean")));
  CHECK(std::isnan(m.at("disp_temp_epe_mean")));
  CHECK(std::isnan(m.at("disp_OPW")));
  CHECK(m.at("disp_OPW_30") == 0.0);  // the release reports 0 unless the value is > 0
  CHECK(m.at("disp_TCC") == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(m.at("disp_RTC") == 1.0);
}

TEST_CASE("moving step edge with the exact flow: OPW 0 for the perfect prediction; RTC of scaled predictions") {
  // The scene moves 3 px right per frame; left of the edge disparity 20 (depth 20 m), right
  // 10 (40 m). The flow t→t+1 is (3, 0); the last 3 columns sample outside and get W = 0.
  const int64_t T = 4, H = 9, W = 40;
  const auto edge = [](int64_t t) { return 12 + 3 * t; };
  const auto left = filled({T, 3, H, W}, [&](int64_t t, int64_t c, int64_t, int64_t x) {
    return x < edge(t) ? 200.f - 40 * c : 50.f + 60 * c;
  });
  const auto gt = filled({T, 1, H, W}, [&](int64_t t, int64_t, int64_t, int64_t x) { return x < edge(t) ? 20.f : 10.f; });
  const auto valid = ones({T, 1, H, W});

  auto flow = constantFlow(3, 0);
  const MetricSet perfect = evaluate(left, gt, gt, valid, flow);
  CHECK(perfect.at("disp_OPW") == 0.0);
  CHECK(perfect.at("disp_OPW_30") == 0.0);
  CHECK(perfect.at("disp_RTC") == 1.0);
  CHECK(perfect.at("disp_RTC_30") == 1.0);
  CHECK(perfect.at("disp_TCC") == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(perfect.at("disp_TCM") == doctest::Approx(1.0).epsilon(1e-12));  // same flow for prediction and GT
  CHECK(perfect.at("disp_epe_mean") == 0.0);
  CHECK(flow.inputRange.size() == size_t(3 * (T - 1)));

  // Odd frames' disparity scaled by s: each pair's depth error is D_gt·(1 − 1/s) on the 37
  // columns with W = 1, the depth ratio is s everywhere.
  for (const float scale : {1.005f, 1.02f}) {
    CAPTURE(scale);
    const auto pred = filled({T, 1, H, W}, [&](int64_t t, int64_t, int64_t y, int64_t x) {
      return t % 2 ? gt(t, 0, y, x) * scale : gt(t, 0, y, x);
    });
    const MetricSet m = evaluate(left, pred, gt, valid, flow);
    const double k = 1 - 1 / double(scale);
    double opw = 0;
    for (int64_t t = 0; t + 1 < T; ++t) opw += k * (20.0 * edge(t) + 40.0 * (37 - edge(t))) / 37;
    opw /= T - 1;
    CHECK(relErr(m.at("disp_OPW"), opw) < 1e-5);
    CHECK(relErr(m.at("disp_OPW_100"), opw) < 1e-5);
    CHECK(relErr(m.at("disp_OPW_50"), opw) < 1e-5);
    CHECK(relErr(m.at("disp_OPW_30"), 20 * k) < 1e-5);  // only the 20 m side is ≤ 30 m in both frames
    CHECK(m.at("disp_RTC") == (scale < 1.01f ? 1.0 : 0.0));
    CHECK(m.at("disp_RTC_30") == (scale < 1.01f ? 1.0 : 0.0));
  }
}

TEST_CASE("OPW/RTC keep flows ≤ 250 and cut larger ones") {
  // Uniform image and GT (disparity 16, depth 25 m). Frame 1's prediction says 50 m for
  // x ≥ 260. Columns x < 20 have flow c: c = 250 reaches x ≥ 260 from x ≥ 10 (10 wrong
  // columns of 300), c = 251 is cut. Other columns look at correct depths.
  const int64_t H = 3, W = 300;
  const auto left = ref::HostTensor({2, 3, H, W}, 100.f);
  const auto gt = ref::HostTensor({2, 1, H, W}, 16.f);
  const auto pred = filled({2, 1, H, W}, [](int64_t t, int64_t, int64_t, int64_t x) { return t == 1 && x >= 260 ? 8.f : 16.f; });
  for (const float c : {250.f, 251.f}) {
    CAPTURE(c);
    FunctionFlow flow([c](int64_t ch, int64_t, int64_t x) { return ch == 1 ? 0.f : x < 20 ? c : x >= 200 ? -100.f : 0.f; });
    const MetricSet m = evaluate(left, pred, gt, ones({2, 1, H, W}), flow);
    CHECK(relErr(m.at("disp_OPW"), c <= 250 ? 25.0 * 10 / 300 : 0.0) < 1e-6);
    CHECK(relErr(m.at("disp_OPW_30"), c <= 250 ? 25.0 * 10 / 300 : 0.0) < 1e-6);
    CHECK(relErr(m.at("disp_RTC"), c <= 250 ? 290.0 / 300 : 1.0) < 1e-6);
  }
}

TEST_CASE("the occlusion weight keeps colour changes under ln(100)/50 of the RGB norm") {
  // Frame 1 is brighter by 13 (‖·‖ = 13·√3/255 = 0.0883 < 0.0921, kept) for x < 10 and by
  // 14 (0.0951, dropped) for 10 ≤ x < 20; the prediction is wrong (50 m for 25 m) for x < 20.
  const int64_t H = 2, W = 30;
  const auto left = filled({2, 3, H, W}, [](int64_t t, int64_t, int64_t, int64_t x) {
    return 100.f + (t == 1 ? (x < 10 ? 13.f : x < 20 ? 14.f : 0.f) : 0.f);
  });
  const auto gt = ref::HostTensor({2, 1, H, W}, 16.f);
  const auto pred = filled({2, 1, H, W}, [](int64_t t, int64_t, int64_t, int64_t x) { return t == 1 && x < 20 ? 8.f : 16.f; });
  auto flow = constantFlow(0, 0);
  const MetricSet m = evaluate(left, pred, gt, ones({2, 1, H, W}), flow);
  CHECK(relErr(m.at("disp_OPW"), 25.0 * 10 / 20) < 1e-6);
  CHECK(relErr(m.at("disp_RTC"), 10.0 / 20) < 1e-6);
  // GT depth 25 ≤ 30 everywhere, so the 30 m variants agree.
  CHECK(m.at("disp_OPW_30") == m.at("disp_OPW"));
  CHECK(m.at("disp_RTC_30") == m.at("disp_RTC"));
}

TEST_CASE("TCC/TCM: empty pairs, normalised flow inputs, the GT-flow cut") {
  // Frame 0 is invalid: pair 0 has an empty mask (TCM 0; TCC compares two zero maps: 1).
  const int64_t T = 3, H = 14, W = 15;
  const auto gt = filled({T, 1, H, W}, [](int64_t t, int64_t, int64_t y, int64_t x) { return 10.f + float((x * 3 + y + t) % 5); });
  const auto valid = filled({T, 1, H, W}, [](int64_t t, int64_t, int64_t, int64_t) { return t == 0 ? 0.f : 1.f; });
  const auto left = ones({T, 3, H, W});
  auto imageFlow = constantFlow(0, 0);
  auto depthFlow = constantFlow(1.5f, -0.5f);
  const MetricSet m = metrics::evaluateSequence({left, gt, gt, valid, 400.0}, imageFlow, depthFlow);
  CHECK(m.at("disp_TCM") == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(m.at("disp_TCC") == doctest::Approx(1.0).epsilon(1e-12));
  // Calls per pair: prediction, then GT; both normalised to 0..255 with the masked GT depth
  // range of frame t (pair 1: exactly 0 and 255).
  REQUIRE(depthFlow.inputRange.size() == 4u);
  CHECK(depthFlow.inputRange[2] == std::pair<float, float>(0.f, 255.f));
  CHECK(depthFlow.inputRange[3] == std::pair<float, float>(0.f, 255.f));
  CHECK(imageFlow.inputRange.size() == 2u);

  // A GT flow over 250 everywhere leaves every mask empty.
  auto farFlow = constantFlow(0, 300);
  CHECK(metrics::evaluateSequence({left, gt, gt, valid, 400.0}, imageFlow, farFlow).at("disp_TCM") == 0.0);
}

TEST_CASE("SSIM: identical maps 1, constant maps by formula, clamp at 0, short dimensions unfiltered") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (const auto [h, w] : {std::pair{20, 31}, std::pair{5, 40}, std::pair{13, 7}, std::pair{4, 4}}) {
    CAPTURE(h);
    CAPTURE(w);
    std::vector<float> a(size_t(h) * w), mirrored(a.size());
    for (auto& v : a) v = u(rng);
    for (size_t i = 0; i < a.size(); ++i) mirrored[i] = 1 - a[i];
    CHECK(metrics::ssim(a.data(), a.data(), h, w) == doctest::Approx(1.0).epsilon(1e-12));
    const std::vector<float> c1(a.size(), 0.5f), c2(a.size(), 0.25f);
    const double want = (2 * 0.5 * 0.25 + 1e-4) / (0.25 + 0.0625 + 1e-4);
    CHECK(metrics::ssim(c1.data(), c2.data(), h, w) == doctest::Approx(want).epsilon(1e-12));
    if (h < 11 && w < 11) {
      // Nothing is filtered: each pixel is its own window (σ = 0), SSIM = the luminance term.
      double l = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        const double x = a[i], y = mirrored[i];
        l += (2 * x * y + 1e-4) / (x * x + y * y + 1e-4);
      }
      CHECK(metrics::ssim(a.data(), mirrored.data(), h, w) == doctest::Approx(l / a.size()).epsilon(1e-12));
    } else {
      // Anti-correlated with similar means: negative SSIM, clamped to 0.
      CHECK(metrics::ssim(a.data(), mirrored.data(), h, w) == 0.0);
    }
  }
}

TEST_CASE("SSIM matches the definition computed directly with the 2-D window") {
  const int h = 15, w = 18;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> a(size_t(h) * w), b(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    a[i] = u(rng);
    b[i] = 0.6f * a[i] + 0.4f * u(rng);
  }
  double g[11], gs = 0;
  for (int k = 0; k < 11; ++k) gs += g[k] = std::exp(-(k - 5) * (k - 5) / 4.5);
  double total = 0;
  for (int y = 0; y + 11 <= h; ++y)
    for (int x = 0; x + 11 <= w; ++x) {
      double m1 = 0, m2 = 0, e11 = 0, e22 = 0, e12 = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          const double wt = g[i] * g[j] / (gs * gs);
          const double va = a[size_t(y + i) * w + x + j], vb = b[size_t(y + i) * w + x + j];
          m1 += wt * va, m2 += wt * vb, e11 += wt * va * va, e22 += wt * vb * vb, e12 += wt * va * vb;
        }
      const double C1 = 1e-4, C2 = 9e-4;
      total += (2 * m1 * m2 + C1) / (m1 * m1 + m2 * m2 + C1) * (2 * (e12 - m1 * m2) + C2) /
               (e11 - m1 * m1 + e22 - m2 * m2 + C2);
    }
  const double want = total / ((h - 10) * (w - 10));
  CHECK(want > 0.3);
  CHECK(metrics::ssim(a.data(), b.data(), h, w) == doctest::Approx(want).epsilon(1e-12));
}

TEST_CASE("host alignment: bilinear at p + f, align_corners, zeros outside") {
  // src(x, y) = 10x + y on a 3×4 map.
  const ref::HostTensor src = filled({1, 1, 3, 4}, [](int64_t, int64_t, int64_t y, int64_t x) { return 10.f * x + y; });
  const auto run = [&](float u, float v) {
    return metrics::align(src, filled({1, 2, 3, 4}, [&](int64_t, int64_t c, int64_t, int64_t) { return c ? v : u; }));
  };
  const auto shift = run(1, 0);
  CHECK(shift(0, 0, 1, 0) == 11.f);
  CHECK(shift(0, 0, 2, 2) == 32.f);
  CHECK(shift(0, 0, 0, 3) == 0.f);  // samples column 4: outside
  const auto half = run(0.5f, 0.25f);
  CHECK(half(0, 0, 0, 0) == doctest::Approx(5.25));
  CHECK(half(0, 0, 1, 3) == doctest::Approx(0.5 * 31.25));  // the right neighbour is outside
  CHECK(half(0, 0, 2, 3) == doctest::Approx(0.5 * 0.75 * 32));  // right and lower neighbours outside
  const auto back = run(-0.5f, 0);
  CHECK(back(0, 0, 1, 0) == doctest::Approx(0.5 * 1));  // the left neighbour (x = −1) is outside
  CHECK(run(-1, -1)(0, 0, 0, 0) == 0.f);
  CHECK(run(std::numeric_limits<float>::quiet_NaN(), 0)(0, 0, 1, 1) == 0.f);
  CHECK_THROWS_AS(metrics::align(src, ref::HostTensor({1, 2, 3, 5})), std::invalid_argument);
}

TEST_CASE("aggregation weights each sequence by its frame count") {
  MetricSet a, b;
  a.set("disp_epe_mean", 1.0);
  a.set("disp_TCC", 0.5);
  b.set("disp_epe_mean", 3.0);
  b.set("disp_TCC", 0.9);
  const MetricSet m = metrics::aggregate({{"a", a, 10}, {"b", b, 30}});
  CHECK(m.at("disp_epe_mean") == doctest::Approx(2.5));
  CHECK(m.at("disp_TCC") == doctest::Approx(0.8));
  MetricSet partial;
  partial.set("disp_epe_mean", 1.0);
  CHECK_THROWS_AS(metrics::aggregate({{"a", a, 10}, {"p", partial, 5}}), std::invalid_argument);
  CHECK_THROWS_AS(metrics::aggregate({{"a", a, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(metrics::aggregate({}), std::invalid_argument);
}

TEST_CASE("the paper's table as text, CSV and JSON") {
  MetricSet m;
  double v = 0.125;
  for (const auto& name : metrics::releaseMetricNames()) m.set(name, v += 1);
  m.set("disp_TCM", std::numeric_limits<double>::quiet_NaN());
  const std::vector<metrics::SequenceResult> rows = {{"seq,1", m, 150}};
  const auto& cols = metrics::paperColumns();
  REQUIRE(cols.size() == 11);

  const std::string text = metrics::formatText(rows, cols);
  CHECK(text.find("OPW_100") < text.find("OPW_30"));
  CHECK(text.find("δ^t_1px") < text.find("TEPE"));
  CHECK(text.find(std::to_string(m.at("disp_OPW_100")).substr(0, 6)) != std::string::npos);

  const std::string csv = metrics::formatCsv(rows, cols);
  CHECK(csv.substr(0, csv.find('\n')) ==
        "sequence,frames,disp_OPW_100,disp_OPW_30,disp_RTC,disp_TCC,disp_TCM,disp_temp_epe_bad_1px,"
        "disp_temp_epe_bad_3px,disp_temp_epe_mean,disp_epe_mean,disp_epe_bad_1px,disp_epe_bad_3px");
  CHECK(csv.find("\"seq,1\",150,") != std::string::npos);
  CHECK(csv.find(",nan,") != std::string::npos);

  const std::string json = metrics::formatJson(rows, metrics::releaseColumns());
  CHECK(json.find("\"disp_TCM\": null") != std::string::npos);
  // OpenCV's JSON reader has no null: read back a finite copy.
  m.set("disp_TCM", 0.75);
  const std::string path = (std::filesystem::temp_directory_path() / "bidacl_test_metrics.json").string();
  std::ofstream(path) << "{\"rows\": " << metrics::formatJson({{"seq,1", m, 150}}, metrics::releaseColumns()) << "}";
  cv::FileStorage fs(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  REQUIRE(fs.isOpened());
  const cv::FileNode row = fs["rows"][0];
  CHECK(static_cast<std::string>(row["sequence"]) == "seq,1");
  CHECK(static_cast<int>(row["frames"]) == 150);
  for (const auto& name : metrics::releaseMetricNames()) CHECK(static_cast<double>(row["metrics"][name]) == m.at(name));
  fs.release();
  std::filesystem::remove(path);
}

TEST_CASE("bad inputs fail with clear errors") {
  const auto four = ones({4, 1, 8, 8});
  auto flow = constantFlow(0, 0);
  CHECK_THROWS_AS(evaluate(ones({4, 3, 8, 8}), four, ones({4, 1, 8, 9}), four, flow), std::invalid_argument);
  CHECK_THROWS_AS(evaluate(ones({4, 3, 8, 8}), ones({4, 2, 8, 8}), ones({4, 2, 8, 8}), ones({4, 2, 8, 8}), flow),
                  std::invalid_argument);
  CHECK_THROWS_AS(evaluate(ones({3, 3, 8, 8}), four, four, four, flow), std::invalid_argument);
  CHECK_THROWS_AS(evaluate(ones({1, 3, 8, 8}), ones({1, 1, 8, 8}), ones({1, 1, 8, 8}), ones({1, 1, 8, 8}), flow),
                  std::invalid_argument);
  // A replayed flow set that runs out, or has another size, says so.
  const ref::HostTensor recorded({2, 2, 8, 8});
  metrics::ReplayFlowSource replay(recorded);
  CHECK_THROWS_AS(metrics::evaluateSequence({ones({4, 3, 8, 8}), four, four, four, 400}, replay, replay),
                  std::runtime_error);
  metrics::ReplayFlowSource small(ref::HostTensor({9, 2, 4, 4}));
  CHECK_THROWS_AS(metrics::evaluateSequence({ones({4, 3, 8, 8}), four, four, four, 400}, small, small),
                  std::runtime_error);
  // A flow source returning the wrong shape is caught.
  class Wrong : public metrics::FlowSource {
    ref::HostTensor flow(const ref::HostTensor&, const ref::HostTensor&) override { return ref::HostTensor({1, 2, 3, 3}); }
  } wrong;
  CHECK_THROWS_AS(metrics::evaluateSequence({ones({4, 3, 8, 8}), four, four, four, 400}, wrong, wrong),
                  std::runtime_error);
}
