// Outputs of a run: disparity formats, depth, preview, slices, point clouds, atomicity.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <thread>

#include "video/io/image.h"
#include "video/io/npy.h"
#include "video/io/pfm.h"
#include "video/output/camera.h"
#include "video/output/colour_scale.h"
#include "video/output/output_set.h"
#include "video/output/panels.h"
#include "tests/support.h"

using namespace bidacl;
using test::TempDir;
namespace fs = std::filesystem;

namespace {

ref::HostTensor disparityFrame(int t, int h, int w) {
  ref::HostTensor d({1, h, w});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d.data[static_cast<size_t>(y) * w + x] = x < w / 2 ? 10.f + t : 20.f;
  return d;
}

}  // namespace

TEST_CASE("a run's outputs: every format, written from several threads, committed at the end") {
  TempDir tmp;
  const int T = 4, H = 12, W = 16;
  output::OutputOptions o;
  o.dir = tmp / "out";
  o.png16 = true;
  o.npy = true;
  o.depth = true;
  o.camera.focal = 100;
  o.camera.baseline = 0.2;
  o.preview = true;
  o.sliceRows = {3};
  o.ply = true;
  output::OutputSet set(o, T, H, W);
  ref::HostTensor left({3, H, W}, 128.f);
  std::vector<std::thread> threads;
  for (int t = T - 1; t >= 0; --t)
    threads.emplace_back([&, t] { set.write(t, "frame" + std::to_string(t), left, disparityFrame(t, H, W)); });
  for (auto& th : threads) th.join();
  CHECK_FALSE(fs::exists(tmp / "out"));
  set.finish();
  CHECK(io::readPfm(tmp / "out/frame2.pfm").data == disparityFrame(2, H, W).data);
  CHECK(io::readDisparityPng16(tmp / "out/frame2.png").data[0] == 12.f);
  const auto stack = io::readNpy(tmp / "out/disparity.npy");
  CHECK(stack.shape == std::vector<int64_t>{T, H, W});
  CHECK(stack.toFloat32()[static_cast<size_t>(3) * H * W] == 13.f);
  CHECK(io::readPfm(tmp / "out/depth/frame1.pfm").data[0] == doctest::Approx(100 * 0.2 / 11));
  cv::VideoCapture video(tmp / "out/preview.mp4");
  REQUIRE(video.isOpened());
  CHECK(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)) == T);
  // The input (grey 128) on the left, then the map, then the colour bar.
  cv::Mat frame;
  REQUIRE(video.read(frame));
  CHECK(frame.cols > 2 * W);
  CHECK(std::abs(frame.at<cv::Vec3b>(H / 2, W / 2)[1] - 128) < 12);
  // The slice: the input's row beside the map's, each frame several rows tall.
  const int k = output::sliceRowsPerFrame(T), mapX = W + 4;
  CHECK(k >= 4);
  const cv::Mat slice = cv::imread(tmp / "out/slice_row3.png");
  CHECK(slice.rows == T * k);
  CHECK(slice.rows >= 256);
  CHECK(slice.cols > 2 * W);
  CHECK(slice.at<cv::Vec3b>(T * k - 1, 0) == cv::Vec3b(128, 128, 128));
  // The right half (disparity 20 in every frame) has one colour in every frame, below
  // the panel's caption.
  CHECK(slice.at<cv::Vec3b>(k - 1, mapX + W - 1) == slice.at<cv::Vec3b>(T * k - 1, mapX + W - 1));
  CHECK(slice.at<cv::Vec3b>(k - 1, mapX) != slice.at<cv::Vec3b>(T * k - 1, mapX));
  std::ifstream ply(tmp / "out/cloud/frame0.ply", std::ios::binary);
  std::string line, vertices;
  while (std::getline(ply, line) && line != "end_header")
    if (line.rfind("element vertex", 0) == 0) vertices = line.substr(15);
  // The two columns at the disparity edge are flying pixels: dropped.
  CHECK(std::stoi(vertices) == H * (W - 2));
  for (const auto& e : fs::directory_iterator(tmp.path)) CHECK(e.path().filename() == "out");
}

TEST_CASE("without PFM outputs the preview and the stack still get every frame") {
  TempDir tmp;
  output::OutputOptions o;
  o.dir = tmp / "out";
  o.pfm = false;
  o.npy = true;
  o.preview = true;
  output::OutputSet set(o, 3, 4, 6);
  for (int t = 0; t < 3; ++t) set.write(t, std::to_string(t), ref::HostTensor({3, 4, 6}), disparityFrame(t, 4, 6));
  set.finish();
  CHECK(io::readNpy(tmp / "out/disparity.npy").toFloat32()[2 * 24] == 12.f);
  CHECK(fs::exists(tmp / "out/preview.mp4"));
  CHECK_FALSE(fs::exists(tmp / "out/.frame-cache"));
  CHECK_FALSE(fs::exists(tmp / "out/0.pfm"));
}

TEST_CASE("an output set that is not finished leaves nothing") {
  TempDir tmp;
  {
    output::OutputOptions o;
    o.dir = tmp / "out";
    output::OutputSet set(o, 2, 4, 4);
    set.write(0, "a", ref::HostTensor({3, 4, 4}), disparityFrame(0, 4, 4));
    CHECK_THROWS_WITH_AS(set.finish(), doctest::Contains("output frame 1 was never written"), std::logic_error);
  }
  CHECK(fs::is_empty(tmp.path));
}

TEST_CASE("outputs refuse what they cannot write") {
  TempDir tmp;
  output::OutputOptions o;
  o.dir = tmp / "out";
  o.depth = true;
  CHECK_THROWS_WITH_AS(output::OutputSet(o, 2, 4, 4), doctest::Contains("need --focal and --baseline"), std::invalid_argument);
  o.depth = false;
  o.sliceRows = {9};
  CHECK_THROWS_WITH_AS(output::OutputSet(o, 2, 4, 4), doctest::Contains("row 9 is outside"), std::invalid_argument);
  o.sliceRows = {};
  output::OutputSet set(o, 2, 4, 4);
  CHECK_THROWS_WITH_AS(set.write(0, "a", ref::HostTensor({3, 4, 4}), ref::HostTensor({1, 4, 5})),
                       doctest::Contains("is not (1, 4, 4)"), std::invalid_argument);
}

TEST_CASE("the colour scale spans the video's percentiles, not each frame's") {
  output::ColourScale scale(0, 0, 0, 100);
  scale.observe(disparityFrame(0, 4, 4));
  scale.observe(disparityFrame(30, 4, 4));
  auto [lo, hi] = scale.range();
  CHECK(lo == doctest::Approx(10).epsilon(0.02));
  CHECK(hi == doctest::Approx(40).epsilon(0.02));
  output::ColourScale fixed(5, 50);
  fixed.observe(disparityFrame(0, 4, 4));
  CHECK(fixed.range() == std::make_pair(5.0, 50.0));
  // Values beyond the histogram's first range widen it.
  output::ColourScale wide(0, 0, 0, 100);
  wide.observe(ref::HostTensor({1, 1, 2}, std::vector<float>{1.f, 3000.f}));
  CHECK(wide.range().second == doctest::Approx(3000).epsilon(0.01));
}

TEST_CASE("OpenCV calibration files give focal length and baseline") {
  TempDir tmp;
  {
    cv::FileStorage fs(tmp / "calib.yaml", cv::FileStorage::WRITE);
    fs << "P1" << (cv::Mat_<double>(3, 4) << 700, 0, 320, 0, 0, 700, 240, 0, 0, 0, 1, 0);
    fs << "P2" << (cv::Mat_<double>(3, 4) << 700, 0, 320, -700 * 120.0, 0, 700, 240, 0, 0, 0, 1, 0);
  }
  auto cam = output::readCalibration(tmp / "calib.yaml");
  CHECK(cam.focal == 700);
  CHECK(cam.baseline == doctest::Approx(0.12));  // 120 mm
  CHECK(cam.cx == 320);
  cam = output::readCalibration(tmp / "calib.yaml", "m");
  CHECK(cam.baseline == doctest::Approx(120));
  {
    cv::FileStorage fs(tmp / "q.yaml", cv::FileStorage::WRITE);
    fs << "Q" << (cv::Mat_<double>(4, 4) << 1, 0, 0, -320, 0, 1, 0, -240, 0, 0, 0, 700, 0, 0, -1 / 0.3, 0);
  }
  cam = output::readCalibration(tmp / "q.yaml");
  CHECK(cam.focal == 700);
  CHECK(cam.baseline == doctest::Approx(0.3));
  {
    cv::FileStorage fs(tmp / "empty.yaml", cv::FileStorage::WRITE);
    fs << "K" << cv::Mat::eye(3, 3, CV_64F);
  }
  CHECK_THROWS_WITH_AS(output::readCalibration(tmp / "empty.yaml"), doctest::Contains("neither 3x4 P1 and P2 nor"),
                       std::runtime_error);
}
