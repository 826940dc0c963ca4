// bidacl demo: its short table (directions, changes, ranges) and what a run writes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tests/support.h"
#include "video/demo/headline.h"
#include "video/metrics/metric_set.h"

using namespace bidacl;
namespace fs = std::filesystem;

namespace {

metrics::MetricSet values(double tepe, double epe, double opw, double bad1, double tcc) {
  metrics::MetricSet m;
  m.set("disp_temp_epe_mean", tepe);
  m.set("disp_epe_mean", epe);
  m.set("disp_OPW_100", opw);
  m.set("disp_epe_bad_1px", bad1);
  m.set("disp_TCC", tcc);
  return m;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the demo's headline gives each metric's direction and its change in %") {
  const std::string t = demo::formatHeadline(values(0.5, 2, 4, 20, 0.2), values(0.25, 1.5, 1, 25, 0.3), "a", "b");
  MESSAGE(t);
  CHECK(contains(t, "TEPE        0.5000 px   0.2500 px   -50.0 %   lower"));
  CHECK(contains(t, "EPE         2.0000 px   1.5000 px   -25.0 %   lower"));
  CHECK(contains(t, "-75.0 %"));
  CHECK(contains(t, "+25.0 %"));
  CHECK(contains(t, "TCC         0.2000      0.3000      +50.0 %   higher"));
  // A value a reader should never see is refused, naming the metric.
  CHECK(contains(test::errorOf([] { demo::formatHeadline(values(NAN, 1, 1, 1, 0), values(1, 1, 1, 1, 0), "a", "b"); }),
                 "TEPE of a"));
  CHECK(contains(test::errorOf([] { demo::formatHeadline(values(1, 1, 1, 1, 0), values(1, 1, 1, 101, 0), "a", "b"); }),
                 "δ_1px of b"));
  CHECK(contains(test::errorOf([] { demo::formatHeadline(values(1, 1, 1e30 * 1e300, 1, 0), values(1, 1, 1, 1, 0), "a", "b"); }),
                 "OPW_100"));
}

TEST_CASE("bidacl demo explains itself and writes its pictures and both tables") {
  test::TempDir tmp;
  const auto run = test::runBidacl("demo --out " + tmp / "d" + " --frames 6 --size 64x128 --quiet", tmp.path);
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  MESSAGE(run.out);
  CHECK(contains(run.out, "raw SGBM leaves "));
  for (const char* line : {"TEPE ", "EPE ", "OPW_100 ", "δ_1px ", "TCC "}) CHECK(contains(run.out, line));
  CHECK(contains(run.out, "metrics.csv"));
  CHECK_FALSE(contains(run.out, "nan"));
  CHECK_FALSE(contains(run.out, " inf"));
  // The full table: a header and two rows of every metric of the release (plus method, frames).
  std::ifstream csv(tmp / "d/metrics.csv");
  std::string header, line;
  REQUIRE(std::getline(csv, header));
  CHECK(std::count(header.begin(), header.end(), ',') == static_cast<std::ptrdiff_t>(metrics::releaseMetricNames().size()) + 1);
  int rows = 0;
  while (std::getline(csv, line)) rows += !line.empty();
  CHECK(rows == 2);
  for (const char* method : {"sgbm", "sgbm+filter"}) {
    CHECK(fs::exists(tmp / ("d/" + std::string(method) + "/preview.mp4")));
    const cv::Mat slice = cv::imread(tmp / ("d/" + std::string(method) + "/slice_row32.png"));
    CHECK(slice.rows >= 256);
  }
  // compare.png: four columns of 128 (input, ground truth, two methods) and a bar; a
  // frame above a slice of at least 256 rows.
  const cv::Mat compare = cv::imread(tmp / "d/compare.png");
  CHECK(compare.cols > 4 * 128);
  CHECK(compare.rows >= 64 + 256);
}
