// File formats and atomic outputs of video/io.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "video/io/atomic_file.h"
#include "video/io/flo.h"
#include "video/io/frame_list.h"
#include "video/io/image.h"
#include "video/io/output_dir.h"
#include "video/io/pfm.h"
#include "tests/support.h"

using namespace bidacl;
using test::TempDir;
namespace fs = std::filesystem;

namespace {

ref::HostTensor ramp(ocl::Shape shape, float scale) {
  ref::HostTensor t(shape);
  for (int64_t i = 0; i < t.count(); ++i) t.at(i) = scale * static_cast<float>((i * 37) % 101) - 7.25f;
  return t;
}

bool noTemporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos ||
        e.path().filename().string().find(".partial-") != std::string::npos)
      return false;
  return true;
}

}  // namespace

TEST_CASE("PFM round trip, one and three channels, with rows stored bottom-up") {
  TempDir dir;
  for (int c : {1, 3}) {
    const auto img = ramp({c, 5, 7}, 0.5f);
    io::writePfm(dir / "a.pfm", img);
    const auto back = io::readPfm(dir / "a.pfm");
    CHECK(back.shape == img.shape);
    CHECK(back.data == img.data);
  }
  // Rows are bottom to top: the file's first data row is the image's last row.
  ref::HostTensor two({1, 2, 1}, std::vector<float>{1.f, 2.f});
  io::writePfm(dir / "b.pfm", two);
  std::ifstream in(dir / "b.pfm", std::ios::binary);
  std::string magic, size, scale;
  std::getline(in, magic);
  std::getline(in, size);
  std::getline(in, scale);
  float first = 0;
  in.read(reinterpret_cast<char*>(&first), 4);
  CHECK(magic == "Pf");
  CHECK(size == "1 2");
  CHECK(scale == "-1");
  CHECK(first == 2.f);
  CHECK(noTemporaries(dir.path));
}

TEST_CASE("a truncated or foreign PFM fails with the file's name") {
  TempDir dir;
  io::writePfm(dir / "a.pfm", ramp({1, 4, 4}, 1.f));
  fs::resize_file(dir / "a.pfm", fs::file_size(dir / "a.pfm") - 5);
  CHECK_THROWS_WITH_AS(io::readPfm(dir / "a.pfm"),
                       doctest::Contains("a.pfm: not a valid PFM file: the header says 4x4x1 (64 bytes of data), the file "
                                         "holds 59 bytes after the header"),
                       std::runtime_error);
  std::ofstream(dir / "b.pfm") << "P6\n4 4\n255\n";
  CHECK_THROWS_WITH_AS(io::readPfm(dir / "b.pfm"), doctest::Contains("b.pfm: not a valid PFM file: magic"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(io::readPfm(dir / "missing.pfm"), doctest::Contains("missing.pfm: cannot open"), std::runtime_error);
}

TEST_CASE(".flo round trip keeps u and v apart") {
  TempDir dir;
  const auto flow = ramp({2, 3, 6}, 1.5f);
  io::writeFlo(dir / "f.flo", flow);
  CHECK(fs::file_size(dir / "f.flo") == 12 + 2 * 3 * 6 * 4);
  const auto back = io::readFlo(dir / "f.flo");
  CHECK(back.shape == flow.shape);
  CHECK(back.data == flow.data);
  fs::resize_file(dir / "f.flo", 20);
  CHECK_THROWS_WITH_AS(io::readFlo(dir / "f.flo"),
                       doctest::Contains("f.flo: the .flo header says 6x3 (144 bytes of data), the file holds 8 bytes"),
                       std::runtime_error);
  CHECK_THROWS_AS(io::writeFlo(dir / "g.flo", ramp({3, 2, 2}, 1.f)), std::invalid_argument);
}

TEST_CASE("KITTI 16-bit disparity PNG: ×256 quantisation, invalid pixels 0") {
  TempDir dir;
  ref::HostTensor d({1, 2, 3}, std::vector<float>{0.f, 1.5f, 37.123f, -2.f, NAN, 250.f});
  io::writeDisparityPng16(dir / "d.png", d);
  cv::Mat raw = cv::imread(dir / "d.png", cv::IMREAD_UNCHANGED);
  REQUIRE(raw.type() == CV_16UC1);
  CHECK(raw.at<uint16_t>(0, 1) == 384);
  CHECK(raw.at<uint16_t>(0, 2) == 9503);
  CHECK(raw.at<uint16_t>(1, 0) == 0);
  CHECK(raw.at<uint16_t>(1, 1) == 0);
  const auto back = io::readDisparityPng16(dir / "d.png");
  CHECK(back.data[1] == 1.5f);
  CHECK(back.data[2] == doctest::Approx(37.123f).epsilon(0.5 / 256 / 37.123));
  CHECK(back.data[5] == 250.f);
  cv::imwrite(dir / "rgb.png", cv::Mat(2, 2, CV_8UC3, cv::Scalar(1, 2, 3)));
  CHECK_THROWS_WITH_AS(io::readDisparityPng16(dir / "rgb.png"), doctest::Contains("rgb.png: a disparity PNG must be 16-bit"),
                       std::runtime_error);
}

TEST_CASE("images read as RGB 0..255: colour order, grey and RGBA converted") {
  TempDir dir;
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));  // B=10 G=20 R=30
  cv::imwrite(dir / "c.png", bgr);
  auto rgb = io::readRgb(dir / "c.png");
  CHECK(rgb.shape == ocl::Shape{3, 2, 3});
  CHECK(rgb.data[0] == 30.f);
  CHECK(rgb.data[6] == 20.f);
  CHECK(rgb.data[12] == 10.f);
  cv::imwrite(dir / "g.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(77)));
  auto grey = io::readRgb(dir / "g.png");
  CHECK(grey.shape == ocl::Shape{3, 2, 2});
  CHECK(grey.data[0] == 77.f);
  CHECK(grey.data[11] == 77.f);
  cv::imwrite(dir / "a.png", cv::Mat(1, 1, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
  auto rgba = io::readRgb(dir / "a.png");
  CHECK(rgba.data == std::vector<float>{3.f, 2.f, 1.f});
  cv::imwrite(dir / "w.png", cv::Mat(1, 1, CV_16UC1, cv::Scalar(65535)));
  CHECK(io::readRgb(dir / "w.png").data[0] == doctest::Approx(255.f));
  io::writeImage8(dir / "o.png", rgb);
  CHECK(io::readRgb(dir / "o.png").data == rgb.data);
  std::ofstream(dir / "junk.png") << "not an image";
  CHECK_THROWS_WITH_AS(io::readRgb(dir / "junk.png"), doctest::Contains("junk.png: not a readable image"), std::runtime_error);
}

TEST_CASE("frames sort naturally and bad directories are named") {
  CHECK(io::naturalLess("frame2.png", "frame10.png"));
  CHECK_FALSE(io::naturalLess("frame10.png", "frame2.png"));
  // Equal values: the shorter digit run first, so the order is total and stable.
  CHECK(io::naturalLess("a1", "a01"));
  CHECK_FALSE(io::naturalLess("a01", "a1"));
  CHECK(io::naturalLess("img_9_b", "img_10_a"));
  CHECK(io::naturalLess("abc", "abd"));
  TempDir dir;
  for (const char* n : {"10.png", "2.PNG", "1.jpg", "notes.txt"}) std::ofstream(dir / n) << "x";
  const auto frames = io::listFrames(dir.path.string());
  REQUIRE(frames.size() == 3);
  CHECK(io::stem(frames[0]) == "1");
  CHECK(io::stem(frames[1]) == "2");
  CHECK(io::stem(frames[2]) == "10");
  CHECK_THROWS_WITH_AS(io::listFrames(dir / "nope"), doctest::Contains("nope: no such directory"), std::runtime_error);
  CHECK_THROWS_WITH_AS(io::listFrames(dir / "notes.txt"), doctest::Contains("notes.txt: not a directory"),
                       std::runtime_error);
  fs::create_directory(dir / "empty");
  CHECK_THROWS_WITH_AS(io::listFrames(dir / "empty"), doctest::Contains("empty: holds no frames"), std::runtime_error);
}

TEST_CASE("an output directory appears only when committed") {
  TempDir dir;
  {
    io::OutputDir out(dir / "run1");
    io::writePfm(out.path("0.pfm"), ramp({1, 2, 2}, 1.f));
    CHECK_FALSE(fs::exists(dir / "run1"));
  }
  CHECK_FALSE(fs::exists(dir / "run1"));
  CHECK(noTemporaries(dir.path));
  {
    io::OutputDir out(dir / "run1");
    io::writePfm(out.path("0.pfm"), ramp({1, 2, 2}, 1.f));
    out.commit();
  }
  CHECK(fs::exists(dir / "run1/0.pfm"));
  // Into an existing non-empty directory: refused, unless it may be replaced as a whole
  // (never merged: a file of an earlier run does not stay).
  std::ofstream(dir / "run1/earlier.txt") << "mine";
  CHECK_THROWS_WITH_AS(io::OutputDir(dir / "run1"), doctest::Contains("run1: exists and is not empty; give --overwrite"),
                       std::invalid_argument);
  {
    io::OutputDir out(dir / "run1", true);
    io::writePfm(out.path("0.pfm"), ramp({1, 3, 3}, 1.f));
    CHECK(fs::exists(dir / "run1/earlier.txt"));
    out.commit();
  }
  CHECK(io::readPfm(dir / "run1/0.pfm").shape == ocl::Shape{1, 3, 3});
  CHECK_FALSE(fs::exists(dir / "run1/earlier.txt"));
  CHECK(noTemporaries(dir.path));
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH_AS(io::OutputDir(dir / "file"), doctest::Contains("exists and is not a directory"), std::invalid_argument);
}

TEST_CASE("an atomic file that is not committed leaves nothing behind") {
  TempDir dir;
  {
    io::AtomicFile f(dir / "x.bin");
    f.stream() << "partial";
  }
  CHECK_FALSE(fs::exists(dir / "x.bin"));
  CHECK(noTemporaries(dir.path));
  CHECK_THROWS_WITH_AS(io::AtomicFile(dir / "no/such/dir/x.bin"), doctest::Contains("x.bin: cannot create"),
                       std::runtime_error);
}
