// Files that lie: headers claiming more data than the file holds are refused before
// anything is allocated (naming the file and both sizes), and NaN and ±inf follow the
// documented rule (README "Invalid values") in disparities, ground truth, annotations
// and checkpoint weights.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/state_dict.h"
#include "tests/support.h"
#include "video/datasets/dynamic_replica_annotations.h"
#include "video/input/disparity_frames.h"
#include "video/input/stereo_source.h"
#include "video/io/disparity_file.h"
#include "video/io/flo.h"
#include "video/io/image.h"
#include "video/io/npy.h"
#include "video/io/pfm.h"

using namespace bidacl;
using test::TempDir;
namespace fs = std::filesystem;

namespace {

void writeBytes(const std::string& path, const std::string& header, size_t zeros) {
  std::ofstream f(path, std::ios::binary);
  f << header << std::string(zeros, '\0');
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a PFM whose header claims more than the file holds is refused before allocating") {
  TempDir dir;
  // The reproductions: 49 KB saying Pf 65536², 40 KB saying Pf 60000², and PF 65536².
  writeBytes(dir / "huge.pfm", "Pf\n65536 65536\n-1\n", 49000);
  // Refused by the header check itself, which names both sizes (nothing was allocated).
  CHECK(contains(test::errorOf([&] { io::readPfm(dir / "huge.pfm"); }),
                 "huge.pfm: not a valid PFM file: the header says 65536x65536x1 (17179869184 bytes of data), "
                 "the file holds 49000 bytes after the header"));
  writeBytes(dir / "60k.pfm", "Pf\n60000 60000\n-1\n", 40000);
  CHECK(contains(test::errorOf([&] { io::readPfm(dir / "60k.pfm"); }), "60k.pfm: not a valid PFM file: the header says 60000x60000x1 (14400000000 bytes"));
  writeBytes(dir / "rgb.pfm", "PF\n65536 65536\n-1\n", 1000);
  CHECK(contains(test::errorOf([&] { io::readPfm(dir / "rgb.pfm"); }), "rgb.pfm: not a valid PFM file: the header says 65536x65536x3 (51539607552 bytes"));
  // Sizes whose product overflows 64 bits, and trailing bytes, are refused too.
  writeBytes(dir / "overflow.pfm", "Pf\n9223372036854775807 9223372036854775807\n-1\n", 16);
  CHECK(contains(test::errorOf([&] { io::readPfm(dir / "overflow.pfm"); }), "more than 2^64 bytes"));
  writeBytes(dir / "long.pfm", "Pf\n2 2\n-1\n", 17);
  CHECK(contains(test::errorOf([&] { io::readPfm(dir / "long.pfm"); }), "(16 bytes of data), the file holds 17 bytes"));
}

TEST_CASE("a PFM scale that gives no byte order (nan, inf, 0) is refused, not read as garbage") {
  TempDir dir;
  for (const char* scale : {"nan", "inf", "-inf", "0", "x"}) {
    CAPTURE(scale);
    writeBytes(dir / "s.pfm", std::string("Pf\n1 1\n") + scale + "\n", 4);
    CHECK(contains(test::errorOf([&] { io::readPfm(dir / "s.pfm"); }), std::string("s.pfm: not a valid PFM file: scale '") + scale + "'"));
  }
}

TEST_CASE("a .flo whose header claims more than the file holds is refused before allocating") {
  TempDir dir;
  auto flo = [&](int32_t w, int32_t h, size_t dataBytes) {
    const float magic = 202021.25f;
    std::string header(12, '\0');
    std::memcpy(header.data(), &magic, 4);
    std::memcpy(header.data() + 4, &w, 4);
    std::memcpy(header.data() + 8, &h, 4);
    writeBytes(dir / "f.flo", header, dataBytes);
    return test::errorOf([&] { io::readFlo(dir / "f.flo"); });
  };
  // The reproductions: 76 bytes declaring 40000² and 65536².
  CHECK(contains(flo(40000, 40000, 64), "f.flo: the .flo header says 40000x40000 (12800000000 bytes of data), the file holds 64 bytes after the header"));
  CHECK(contains(flo(65536, 65536, 64), "f.flo: the .flo header says 65536x65536 (34359738368 bytes of data)"));
  CHECK(contains(flo(-3, 2, 64), "f.flo: .flo size -3x2 is invalid"));
  CHECK(flo(2, 4, 64) == "(no error)");
}

TEST_CASE("a .npy whose shape claims more than the file holds is refused") {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (9999999999,), }";
  header.append(64 - (10 + header.size() + 1) % 64, ' ');
  header.push_back('\n');
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8) + char(header.size() & 0xff) + char(header.size() >> 8) + header;
  bytes.append(8, '\0');
  const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
  CHECK(test::errorOf([&] { io::parseNpy(data, bytes.size(), "b.npy"); }) ==
        "npy file b.npy: truncated data: shape needs 39999999996 bytes, file has 8");
}

TEST_CASE("a PNG whose header claims more pixels than deflate can pack in the file is refused before decoding") {
  TempDir dir;
  cv::Mat m(4, 4, CV_16UC1, cv::Scalar(512));
  REQUIRE(cv::imwrite(dir / "d.png", m));
  std::string bytes;
  {
    std::ifstream f(dir / "d.png", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  CHECK(io::readDisparityPng16(dir / "d.png").data[5] == 2.f);
  // IHDR width and height (big-endian) at bytes 16 and 20.
  for (int i = 0; i < 2; ++i) {
    bytes[16 + 4 * i] = 0;
    bytes[17 + 4 * i] = 1;
    bytes[18 + 4 * i] = 0;
    bytes[19 + 4 * i] = 0;
  }
  std::ofstream(dir / "huge.png", std::ios::binary) << bytes;
  const std::string e = test::errorOf([&] { io::readDisparityPng16(dir / "huge.png"); });
  CHECK(contains(e, "huge.png: the PNG header says 65536x65536 (8590000128 bytes once inflated), more than the file's " +
                        std::to_string(bytes.size()) + " bytes can hold"));
  CHECK(contains(test::errorOf([&] { io::readRgb(dir / "huge.png"); }), "huge.png: the PNG header says 65536x65536"));
  std::ofstream(dir / "j.png", std::ios::binary) << "\xff\xd8\xff not a png";
  CHECK(contains(test::errorOf([&] { io::readDisparityPng16(dir / "j.png"); }), "j.png: not a PNG file"));
}

TEST_CASE("a video whose header counts more frames than it decodes is refused naming the file and both counts") {
  TempDir dir;
  {
    cv::VideoWriter w(dir / "sbs.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(96, 32));
    REQUIRE(w.isOpened());
    for (int i = 0; i < 8; ++i) w.write(cv::Mat(32, 96, CV_8UC3, cv::Scalar(30 * i, 255 - 30 * i, 7 * i)));
  }
  REQUIRE(input::openSideBySide(dir / "sbs.avi")->frameCount() == 8);
  // The reproduction: a download cut short keeps the AVI header's 8 frames but loses the
  // last frames and the index.
  fs::copy_file(dir / "sbs.avi", dir / "cut.avi");
  fs::resize_file(dir / "cut.avi", fs::file_size(dir / "sbs.avi") * 4 / 5);
  const std::string e = test::errorOf([&] { input::openSideBySide(dir / "cut.avi"); });
  const std::string claim = (dir / "cut.avi") + ": the header says 8 frames, the file decodes ";
  REQUIRE(contains(e, claim));
  const int decoded = std::stoi(e.substr(e.find(claim) + claim.size()));
  CHECK(decoded >= 1);
  CHECK(decoded < 8);
  // Through the tool: refused before any output is written.
  const auto r = test::runBidacl("run --sbs " + dir / "cut.avi" + " --out " + dir / "out" + " --method sgbm --quiet", dir.path);
  CHECK(r.exitCode == 1);
  CHECK(contains(r.err, claim + std::to_string(decoded) + " (a truncated or damaged video)"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("disparity maps: PFM ±inf and KITTI 0 are invalid pixels, NaN is refused naming file, frame and position") {
  TempDir dir;
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  io::writePfm(dir / "a.pfm", ref::HostTensor({1, 2, 3}, {1, inf, 3, -inf, 5, 6}));
  const auto d = io::readDisparityMap(dir / "a.pfm");
  CHECK(d.data == std::vector<float>{1, 0, 3, 0, 5, 6});
  io::writePfm(dir / "b.pfm", ref::HostTensor({1, 2, 3}, {1, 2, 3, 4, nan, nan}));
  CHECK(test::errorOf([&] { io::readDisparityMap(dir / "b.pfm", 7); }) ==
        dir / "b.pfm" + " (frame 7): holds NaN values (first nan at x=1, y=1; 2 in all)");

  // stabilize's inputs: the invalid pixels are filled, NaN is refused.
  fs::create_directories(dir / "disp");
  fs::copy(dir / "a.pfm", dir / "disp/000000.pfm");
  const input::DisparityFrames frames(dir / "disp");
  const auto filled = frames.read(0, 2, 3);
  for (float v : filled.data) CHECK(v > 0.f);
  fs::copy(dir / "b.pfm", dir / "disp/000001.pfm");
  CHECK(contains(test::errorOf([&] { input::DisparityFrames(dir / "disp").read(1, 2, 3); }),
                 "000001.pfm (frame 1): holds NaN values (first nan at x=1, y=1"));
}

TEST_CASE("finite checks name the first position and the count") {
  const float inf = std::numeric_limits<float>::infinity();
  const ref::HostTensor flow({2, 2, 2}, {0, 0, 0, 0, 0, 1, inf, 0});
  CHECK(test::errorOf([&] { io::requireFinite(flow, "f.flo"); }) ==
        "f.flo: holds non-finite values (first inf at x=0, y=1, channel 1; 1 in all)");
  CHECK(test::errorOf([&] { io::requireNoNaN(flow, "f.flo"); }) == "(no error)");
}

TEST_CASE("a NaN or infinite checkpoint weight is refused naming the file, the key and the element") {
  const std::string header = R"({"w":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]}})";
  std::vector<uint8_t> bytes(8 + header.size() + 16, 0);
  const uint64_t n = header.size();
  std::memcpy(bytes.data(), &n, 8);
  std::copy(header.begin(), header.end(), bytes.begin() + 8);
  const float values[4] = {1, 2, std::numeric_limits<float>::quiet_NaN(), 4};
  std::memcpy(bytes.data() + 8 + header.size(), values, 16);
  const auto sd = checkpoint::parseStateDict(checkpoint::Bytes::own(bytes), "nan.safetensors");
  checkpoint::CheckpointWeights weights(sd, true, "test");
  const std::string e = test::errorOf([&] { weights.fetch({{"w"}, {2, 2}}); });
  CHECK(contains(e, "nan.safetensors"));
  CHECK(contains(e, "w holds nan at element 2 (flat index of shape 2x2): weights must be finite"));
}

TEST_CASE("Dynamic Replica annotations: out-of-order frames are sorted and flagged, numbers out of range refused") {
  auto frame = [](const char* view, int number, double tx) {
    return std::string(R"({"sequence_name":"s","frame_number":)") + std::to_string(number) + R"(,"camera_name":")" + view +
           R"(","image":{"path":"i.png","size":[4,6]},"depth":"d.png","viewpoint":{"T":[)" + std::to_string(tx) +
           R"(,0,0],"focal_length":[1,1]}})";
  };
  const std::string inOrder = "[" + frame("left", 0, 0) + "," + frame("left", 1, 0) + "," + frame("right", 0, 1) + "," +
                              frame("right", 1, 1) + "]";
  auto parsed = datasets::parseDynamicReplicaAnnotations(inOrder, "a.jgz", "split");
  REQUIRE(parsed.size() == 1);
  CHECK_FALSE(parsed[0].reordered);
  const std::string shuffled = "[" + frame("left", 1, 0) + "," + frame("left", 0, 0) + "," + frame("right", 0, 1) + "," +
                               frame("right", 1, 1) + "]";
  parsed = datasets::parseDynamicReplicaAnnotations(shuffled, "a.jgz", "split");
  CHECK(parsed[0].reordered);
  CHECK(parsed[0].left[0].number == 0);
  CHECK(parsed[0].left[1].number == 1);
  CHECK(parsed[0].right[1].translation[0] == 1.0);

  std::string bad = inOrder;
  bad.replace(bad.find("\"frame_number\":0"), 16, "\"frame_number\":1e30");
  CHECK(contains(test::errorOf([&] { datasets::parseDynamicReplicaAnnotations(bad, "a.jgz", "split"); }),
                 "a.jgz: annotation 0.frame_number: expected an integer from 0 to 2147483647"));
  bad = inOrder;
  bad.replace(bad.find("[4,6]"), 5, "[4,-6]");
  CHECK(contains(test::errorOf([&] { datasets::parseDynamicReplicaAnnotations(bad, "a.jgz", "split"); }),
                 "a.jgz: annotation 0.image.size: expected an integer from 1 to 65536"));
}
