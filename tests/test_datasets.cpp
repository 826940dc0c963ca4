// The dataset loaders on tests/fixtures/datasets (written by tools/fixtures/
// dataset_fixtures.py in each dataset's own formats): decoded values checked by hand
// against the documented encodings, and errors that name the file.
#include <doctest/doctest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "tests/support.h"
#include "video/datasets/decode.h"
#include "video/datasets/dataset.h"
#include "video/datasets/synthetic.h"

using namespace bidacl;
namespace fs = std::filesystem;

namespace {

std::string fixture(const std::string& name) { return test::fixturePath("datasets/" + name); }

float at(const ref::HostTensor& t, int c, int y, int x) {
  return t.data[(static_cast<size_t>(c) * t.dim(1) + y) * t.dim(2) + x];
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::unique_ptr<datasets::Dataset> open(const std::string& name, const std::string& root,
                                        datasets::DatasetOptions options = {}) {
  return datasets::openDataset(name, root, options);
}

// A copy of a fixture dataset to break.
std::string copyOf(const test::TempDir& dir, const std::string& name) {
  fs::copy(fixture(name), dir / name, fs::copy_options::recursive);
  return dir / name;
}

// The fixtures' image of seed s: R = 10x + y + s, G = 20y + s, B = 7s (as uint8).
void checkPixel(const ref::HostTensor& image, int y, int x, int seed) {
  CHECK(at(image, 0, y, x) == (10 * x + y + seed) % 256);
  CHECK(at(image, 1, y, x) == (20 * y + seed) % 256);
  CHECK(at(image, 2, y, x) == 7 * seed % 256);
}

}  // namespace

TEST_CASE("float16 bits decode as IEEE binary16") {
  CHECK(datasets::halfToFloat(0x3C00) == 1.f);
  CHECK(datasets::halfToFloat(0xC000) == -2.f);
  CHECK(datasets::halfToFloat(0x3555) == doctest::Approx(0.333251953125).epsilon(1e-12));
  CHECK(datasets::halfToFloat(0x7BFF) == 65504.f);
  CHECK(datasets::halfToFloat(0x0001) == std::ldexp(1.f, -24));  // smallest subnormal
  CHECK(datasets::halfToFloat(0x03FF) == std::ldexp(1023.f, -24));
  CHECK(std::isinf(datasets::halfToFloat(0x7C00)));
  CHECK(std::isnan(datasets::halfToFloat(0x7E00)));
  CHECK(std::signbit(datasets::halfToFloat(0x8000)));
}

TEST_CASE("dataset names, the paper's frame limits and unknown names") {
  CHECK(datasets::datasetNames() ==
        std::vector<std::string>{"sintel", "dynamic_replica", "kitti", "infinigen", "southkensington", "synthetic"});
  CHECK(datasets::paperFramesLimit("dynamic_replica") == 150);
  CHECK(datasets::paperFramesLimit("infinigen") == 150);
  CHECK(datasets::paperFramesLimit("kitti") == 300);
  CHECK(datasets::paperFramesLimit("sintel") == 0);
  const std::string e = test::errorOf([] { open("middlebury", fixture("sintel")); });
  CHECK(contains(e, "unknown dataset 'middlebury'"));
  CHECK(contains(e, "dynamic_replica"));
  CHECK(contains(test::errorOf([] { open("sintel", "/nonexistent/sintel"); }), "/nonexistent/sintel: no such directory"));
}

TEST_CASE("Sintel: disparity PNG 4R + G/64 + B/16384, occlusion mask, camera f·B = fx · 0.1") {
  const auto ds = open("sintel", fixture("sintel"));
  REQUIRE(ds->size() == 2);
  CHECK(ds->framesLimit() == 0);
  const auto& alley = ds->sequence(0);
  CHECK(alley.name() == "alley_1");
  CHECK(alley.frames() == 3);
  CHECK(alley.focalBaseline() == doctest::Approx(112.0).epsilon(1e-12));
  CHECK(ds->sequence(1).name() == "bamboo_2");
  CHECK(ds->sequence(1).frames() == 2);
  CHECK(ds->sequence(1).focalBaseline() == doctest::Approx(113.0).epsilon(1e-12));
  CHECK_FALSE(ds->hasGroundTruthFlow());

  const auto truth = alley.groundTruth(0);
  REQUIRE(truth.disparity.shape == ocl::Shape{1, 4, 6});
  CHECK(at(truth.disparity, 0, 0, 1) == 10.25f);   // R = 2, G = 144
  CHECK(at(truth.disparity, 0, 1, 3) == 300.5f);   // R = 75, G = 32
  CHECK(at(truth.disparity, 0, 2, 2) == 0.015625f);  // G = 1
  CHECK(at(truth.disparity, 0, 3, 4) == 8.00390625f);  // R = 2, B = 64
  CHECK(at(truth.disparity, 0, 3, 5) == 8.f);
  CHECK(at(alley.groundTruth(2).disparity, 0, 3, 5) == 10.f);
  CHECK(at(truth.valid, 0, 0, 0) == 0.f);  // d = 0
  CHECK(at(truth.valid, 0, 1, 2) == 0.f);  // occluded
  CHECK(at(truth.valid, 0, 2, 5) == 1.f);  // out of frame: kept, as the release keeps it
  CHECK(at(truth.valid, 0, 3, 5) == 1.f);
  double valid = 0;
  for (float v : truth.valid.data) valid += v;
  CHECK(valid == 22);

  auto stereo = alley.stereo();
  CHECK(stereo->frameCount() == 3);
  const auto pair = stereo->read(1);
  checkPixel(pair.first, 1, 2, 1);
  checkPixel(pair.second, 1, 2, 51);

  datasets::DatasetOptions o;
  o.pass = "final";
  o.excludeOutOfFrame = true;
  o.framesLimit = 2;
  const auto final = open("sintel", fixture("sintel/training"), o);  // the training folder itself works too
  CHECK(final->sequence(0).frames() == 2);
  checkPixel(final->sequence(0).stereo()->read(1).first, 1, 2, 6);
  CHECK(at(final->sequence(0).groundTruth(0).valid, 0, 2, 5) == 0.f);
  o.pass = "albedo";
  CHECK(contains(test::errorOf([&] { open("sintel", fixture("sintel"), o); }), "clean or final"));
}

TEST_CASE("Sintel: errors name the file") {
  test::TempDir dir;
  const std::string root = copyOf(dir, "sintel");
  const std::string cam = root + "/training/camdata_left/alley_1/frame_0001.cam";
  fs::resize_file(cam, 100);
  std::string e = test::errorOf([&] { open("sintel", root); });
  CHECK(contains(e, cam));
  CHECK(contains(e, "172 bytes"));
  fs::remove(cam);
  e = test::errorOf([&] { open("sintel", root); });
  CHECK(contains(e, root + "/training/camdata_left/alley_1"));
  CHECK(contains(e, "holds 2 .cam files but the left view has 3 frames"));

  fs::remove_all(root + "/training/camdata_left");
  fs::copy(fixture("sintel/training/camdata_left"), root + "/training/camdata_left", fs::copy_options::recursive);
  const std::string disparity = root + "/training/disparities/bamboo_2/frame_0002.png";
  std::ofstream(disparity) << "not a png";
  const auto ds = open("sintel", root);
  e = test::errorOf([&] { ds->sequence(1).groundTruth(1); });
  CHECK(contains(e, disparity));
  CHECK(contains(e, "not a readable image"));
}

TEST_CASE("Dynamic Replica: annotations, float16 depth, f·B from the viewpoints, flow PNG") {
  const auto ds = open("dynamic_replica", fixture("dynamic_replica"));
  REQUIRE(ds->size() == 2);
  CHECK(ds->framesLimit() == 150);
  const auto& a = ds->sequence(0);
  const auto& b = ds->sequence(1);
  CHECK(a.name() == "a1b2c3-3_obj");
  CHECK(a.frames() == 3);
  CHECK(b.name() == "d4e5f6-1_obj");
  CHECK(b.frames() == 2);
  // ndc_norm_image_bounds: fx = 2 · W/2 = 6, baseline 0.5; ndc_isotropic: fx = 2 · min(W, H)/2 = 4, baseline 0.25.
  CHECK(a.focalBaseline() == 3.0);
  CHECK(b.focalBaseline() == 1.0);

  const auto truth = a.groundTruth(0);
  CHECK(at(truth.disparity, 0, 0, 0) == 1.5f);  // depth 2
  CHECK(at(truth.disparity, 0, 0, 1) == 6.f);   // depth 0.5
  CHECK(at(truth.disparity, 0, 1, 0) == 3.f / 65504.f);
  CHECK(at(truth.disparity, 0, 1, 1) == 3.f);   // depth 1 in frame 0
  CHECK(at(a.groundTruth(2).disparity, 0, 1, 1) == 1.f);  // depth 3 in frame 2
  const float valid[] = {1, 1, 0, 0, 0, 0};  // 2, 0.5, missing, subnormal, inf, d = 768 ≥ 512
  for (int x = 0; x < 6; ++x) CHECK_MESSAGE(at(truth.valid, 0, 0, x) == valid[x], "x = " << x);
  CHECK(at(truth.valid, 0, 1, 0) == 1.f);
  CHECK(at(b.groundTruth(1).disparity, 0, 1, 1) == 0.5f);  // f·B 1, depth 2

  // The file lists sequence B's views and frames in reverse: order comes from the annotations.
  const auto pair = b.stereo()->read(1);
  checkPixel(pair.first, 1, 2, 3);
  checkPixel(pair.second, 1, 2, 103);

  REQUIRE(a.hasGroundTruthFlow());
  CHECK_FALSE(b.hasGroundTruthFlow());
  CHECK_FALSE(ds->hasGroundTruthFlow());
  const auto flow = a.groundTruthFlow(1);
  REQUIRE(flow.shape == ocl::Shape{2, 4, 6});
  CHECK(at(flow, 0, 0, 0) == 2.5f);
  CHECK(at(flow, 1, 2, 3) == -0.25f);
  CHECK(at(flow, 0, 3, 5) == 1000.f);  // masked out
  CHECK(at(flow, 1, 3, 5) == 1000.f);
  CHECK_THROWS_AS(a.groundTruthFlow(2), std::out_of_range);

  datasets::DatasetOptions one;
  one.framesLimit = 2;
  CHECK(open("dynamic_replica", fixture("dynamic_replica/test"), one)->sequence(0).frames() == 2);
}

TEST_CASE("Dynamic Replica: errors name the annotation file or the frame file") {
  test::TempDir dir;
  const std::string root = copyOf(dir, "dynamic_replica");
  const std::string jgz = root + "/test/frame_annotations_test.jgz";
  auto writeGzip = [&](const std::string& text) {
    gzFile f = gzopen(jgz.c_str(), "wb");
    REQUIRE(f != nullptr);
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
  };
  const std::string depth = root + "/test/a1b2c3-3_obj_source_left/depths/a1b2c3-3_obj_source_left_0001.geometric.png";
  fs::remove(depth);
  std::string e = test::errorOf([&] { open("dynamic_replica", root); });
  CHECK(contains(e, depth));
  CHECK(contains(e, "no such file"));

  writeGzip("[{\"sequence_name\": \"s\", \"camera_name\": \"left\", \"frame_number\": 0, \"image\": {\"path\": \"x.png\", \"size\": [4, 6]}}]");
  e = test::errorOf([&] { open("dynamic_replica", root); });
  CHECK(contains(e, jgz));
  CHECK(contains(e, "annotation 0: missing \"viewpoint\""));
  writeGzip("[{\"sequence_name\": \"s\", \"camera_name\": \"left\", \"frame_number\": 4294967296}]");
  CHECK(contains(test::errorOf([&] { open("dynamic_replica", root); }),
                 jgz + ": annotation 0.frame_number: expected an integer from 0 to 2147483647"));
  writeGzip("[{\"sequence_name\": \"s\", \"sequence_name\": \"t\"}]");
  CHECK(test::errorOf([&] { open("dynamic_replica", root); }) ==
        jgz + ": JSON: member \"sequence_name\" given twice in one object");
  writeGzip("[{\"sequence_name\": ");
  CHECK(contains(test::errorOf([&] { open("dynamic_replica", root); }), jgz + ": JSON:"));
  std::ofstream(jgz) << "plain text";
  CHECK(test::errorOf([&] { open("dynamic_replica", root); }) == jgz + ": not a gzip file");
  fs::remove(jgz);
  e = test::errorOf([&] { open("dynamic_replica", root); });
  CHECK(contains(e, jgz));
  CHECK(contains(e, "no such file"));
}

TEST_CASE("KITTI Depth: 16-bit depth / 256, sparse validity, f·B from calib_cam_to_cam.txt, the test split") {
  const auto ds = open("kitti", fixture("kitti"));
  REQUIRE(ds->size() == 1);  // drive 0001 is not in the paper's test split
  CHECK(ds->framesLimit() == 300);
  const auto& s = ds->sequence(0);
  CHECK(s.name() == "2011_09_26_drive_0002_sync");
  CHECK(s.frames() == 3);
  CHECK(s.focalBaseline() == doctest::Approx(700 * 0.54).epsilon(1e-12));
  const auto truth = s.groundTruth(0);
  const float fb = static_cast<float>(s.focalBaseline());
  CHECK(at(truth.disparity, 0, 0, 0) == 0.f);
  CHECK(at(truth.disparity, 0, 0, 1) == fb / 10.f);  // 2560 / 256 = 10 m
  CHECK(at(truth.disparity, 0, 0, 2) == fb / 255.99609375f);
  CHECK(at(truth.disparity, 0, 0, 3) == fb);
  CHECK(at(truth.disparity, 0, 1, 0) == fb / 15.f);  // frame 0000000005: 256 · 15
  const float valid[] = {0, 1, 1, 1, 0, 1};  // no point, 10 m, 256 m, 1 m, 0.5 m (d = 756), 15 m
  for (int x = 0; x < 6; ++x) CHECK_MESSAGE(at(truth.valid, 0, 0, x) == valid[x], "x = " << x);
  // Frames are the annotated ones: 0000000004.png has no depth and is skipped.
  checkPixel(s.stereo()->read(0).first, 1, 2, 5);
  checkPixel(s.stereo()->read(0).second, 1, 2, 65);

  datasets::DatasetOptions all;
  all.split = "all";
  const auto both = open("kitti", fixture("kitti"), all);
  REQUIRE(both->size() == 2);
  CHECK(both->sequence(0).name() == "2011_09_26_drive_0001_sync");
  all.split = "everything";
  CHECK(contains(test::errorOf([&] { open("kitti", fixture("kitti"), all); }), "test, val, train or all"));
}

TEST_CASE("KITTI Depth: errors name the calibration or the image") {
  test::TempDir dir;
  const std::string root = copyOf(dir, "kitti");
  const std::string calib = root + "/input/2011_09_26/calib_cam_to_cam.txt";
  std::ofstream(calib) << "calib_time: 09-Jan-2012 13:57:47\nP_rect_02: 1 0 0 0 0 1 0 0 0 0 1 0\nT_02: 0 0 0\n";
  CHECK(test::errorOf([&] { open("kitti", root); }) == calib + ": no T_03");
  std::ofstream(calib) << "P_rect_02: 1 0 0\nT_02: 0 0 0\nT_03: 1 0 0\n";
  CHECK(test::errorOf([&] { open("kitti", root); }) == calib + ": P_rect_02 must hold 12 numbers");
  fs::copy_file(fixture("kitti/input/2011_09_26/calib_cam_to_cam.txt"), calib, fs::copy_options::overwrite_existing);
  const std::string image = root + "/input/2011_09_26/2011_09_26_drive_0002_sync/image_03/data/0000000006.png";
  fs::remove(image);
  const std::string e = test::errorOf([&] { open("kitti", root); });
  CHECK(contains(e, image));
  CHECK(contains(e, "no such file"));
}

TEST_CASE("Infinigen SV: depth .npy, camview .npz (stored and deflated), dense validity") {
  const auto ds = open("infinigen", fixture("infinigen"));
  REQUIRE(ds->size() == 1);
  const auto& s = ds->sequence(0);
  CHECK(s.name() == "scene001");
  CHECK(s.frames() == 3);
  CHECK(s.focalBaseline() == doctest::Approx(4.0).epsilon(1e-12));  // K[0,0] = 8, ‖(0.3, 0.4, 0)‖ = 0.5
  const auto truth = s.groundTruth(0);
  const float fb = static_cast<float>(s.focalBaseline());
  CHECK(at(truth.disparity, 0, 0, 0) == fb / 2.f);
  CHECK(at(truth.disparity, 0, 1, 0) == fb);  // depth 1
  CHECK(at(s.groundTruth(2).disparity, 0, 1, 0) == fb / 3.f);
  const float valid[] = {1, 0, 0, 0, 0, 1};  // 2 m, inf, d = 800, NaN, 0, 1 m
  for (int x = 0; x < 6; ++x) CHECK_MESSAGE(at(truth.valid, 0, 0, x) == valid[x], "x = " << x);
  checkPixel(s.stereo()->read(2).first, 1, 2, 2);
  checkPixel(s.stereo()->read(2).second, 1, 2, 32);

  test::TempDir dir;
  const std::string root = copyOf(dir, "infinigen");
  const std::string depth = root + "/test/scene001/frames/Depth/camera_0/Depth_0_0_0002_0.npy";
  fs::copy_file(fixture("infinigen/test/scene001/frames/camview/camera_0/camview_0_0_0001_0.npz"),
                depth + ".npz");
  fs::remove(depth);
  fs::rename(depth + ".npz", depth);
  const auto broken = open("infinigen", root);
  const std::string e = test::errorOf([&] { broken->sequence(0).groundTruth(1); });
  CHECK(contains(e, depth));
  CHECK(contains(e, "not a .npy file"));
  const std::string camview = root + "/test/scene001/frames/camview/camera_1/camview_0_0_0001_1.npz";
  std::ofstream(camview) << "PK broken";
  CHECK(contains(test::errorOf([&] { open("infinigen", root); }), camview));
}

TEST_CASE("SouthKensington SV: stereo frames and the camera, no ground truth") {
  const auto ds = open("southkensington", fixture("southkensington"));
  REQUIRE(ds->size() == 2);
  CHECK(ds->framesLimit() == 300);
  CHECK_FALSE(ds->hasGroundTruth());
  CHECK(ds->sequence(0).name() == "video001");
  CHECK(ds->sequence(0).frames() == 3);
  CHECK(ds->sequence(0).focalBaseline() == doctest::Approx(700 * 0.12).epsilon(1e-12));
  CHECK(ds->sequence(1).focalBaseline() == 0.0);  // no tracking_data.txt
  checkPixel(ds->sequence(1).stereo()->read(1).second, 1, 2, 41);
  CHECK(contains(test::errorOf([&] { ds->sequence(0).groundTruth(0); }), "no ground truth"));

  test::TempDir dir;
  const std::string root = copyOf(dir, "southkensington");
  const std::string camera = root + "/video001/tracking_data.txt";
  std::ofstream(camera) << "Intrinsic: [[700. 0.] [0. 700.]]\n";
  CHECK(test::errorOf([&] { open("southkensington", root); }) == camera + ": the intrinsic matrix must hold 3x3 numbers");
  fs::remove(root + "/video002/images/right/right000001.png");
  fs::remove(camera);
  CHECK(contains(test::errorOf([&] { open("southkensington", root); }), root + "/video002/images: 2 left and 1 right frames"));
}

TEST_CASE("the synthetic layout behind the Dataset interface reads what SyntheticSequence reads") {
  const test::RenderedDataset data(24, 40, 4, 2);
  datasets::DatasetOptions limit;
  limit.framesLimit = 3;
  const auto ds = open("synthetic", data.root.string(), limit);
  REQUIRE(ds->size() == 2);
  CHECK(ds->hasGroundTruthFlow());
  const datasets::SyntheticSequence direct((data.root / "seq0001").string());
  const auto& s = ds->sequence(1);
  CHECK(s.name() == "seq0001");
  CHECK(s.frames() == 3);
  CHECK(s.focalBaseline() == direct.camera().focalBaseline());
  const auto valid = direct.validDisparity();
  const size_t plane = 24 * 40;
  for (int t = 0; t < 3; ++t) {
    CAPTURE(t);
    const auto truth = s.groundTruth(t);
    CHECK(truth.disparity.data == direct.disparity(t).data);
    CHECK(std::equal(truth.valid.data.begin(), truth.valid.data.end(), valid.data.begin() + static_cast<std::ptrdiff_t>(plane * t)));
    CHECK(s.stereo()->read(t).first.data == direct.left(t).data);
  }
  CHECK(s.stereo()->frameCount() == 3);
  CHECK(s.groundTruthFlow(1).data == direct.flowForward(1).data);
  CHECK_THROWS_AS(s.groundTruthFlow(2), std::out_of_range);  // frame 3 is cut
}
