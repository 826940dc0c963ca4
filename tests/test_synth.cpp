// Procedural stereo videos (video/synth), the dataset writer, the synthetic loader and
// `bidacl synth`: exact geometry, consistency of the ground truth with the images,
// determinism, round trip and errors.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sys/wait.h>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "video/datasets/synthetic.h"
#include "video/io/flo.h"
#include "video/io/image.h"
#include "video/io/pfm.h"
#include "video/synth/dataset_writer.h"
#include "video/synth/raycast.h"
#include "video/synth/renderer.h"
#include "video/synth/scene_generator.h"
#include "tests/support.h"

using namespace bidacl;
using test::TempDir;
using namespace bidacl::synth;
namespace fs = std::filesystem;
using Stream = layout::Stream;

namespace {

float at(const ref::HostTensor& t, int c, int y, int x) {
  return t.data[(static_cast<size_t>(c) * t.dim(1) + y) * t.dim(2) + x];
}

// The alignment of docs/release-conventions.md#alignment: bilinear sampling of `image` at
// p + (dx, dy), pixel centres at integers, zeros outside. (Private to this test until
// video/metrics provides one.)
ref::HostTensor align(const ref::HostTensor& image, const ref::HostTensor& dx, const ref::HostTensor& dy) {
  const int c = static_cast<int>(image.dim(0)), h = static_cast<int>(image.dim(1)), w = static_cast<int>(image.dim(2));
  ref::HostTensor out({c, h, w});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double sx = x + at(dx, 0, y, x), sy = y + at(dy, 0, y, x);
      const int x0 = static_cast<int>(std::floor(sx)), y0 = static_cast<int>(std::floor(sy));
      const double fx = sx - x0, fy = sy - y0;
      for (int ch = 0; ch < c; ++ch) {
        double v = 0;
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i) {
            const int xi = x0 + i, yj = y0 + j;
            if (xi < 0 || yj < 0 || xi >= w || yj >= h) continue;
            v += (i ? fx : 1 - fx) * (j ? fy : 1 - fy) * at(image, ch, yj, xi);
          }
        out.data[(static_cast<size_t>(ch) * h + y) * w + x] = static_cast<float>(v);
      }
    }
  return out;
}

ref::HostTensor channel(const ref::HostTensor& t, int c, float scale = 1) {
  ref::HostTensor out({1, t.dim(1), t.dim(2)});
  const size_t n = static_cast<size_t>(t.dim(1) * t.dim(2));
  for (size_t i = 0; i < n; ++i) out.data[i] = scale * t.data[c * n + i];
  return out;
}

// How well `warped` reproduces `target`: mean absolute error (0..255, over RGB) and the
// fraction of failures (error above 40) on the pixels the occlusion map keeps, on those
// of them away from motion boundaries ("interior": no neighbour displaced by 0.5 px more
// or less, and none occluded; at a boundary bilinear sampling mixes two surfaces), and
// the mean error on the pixels the map removes.
struct WarpError {
  double keptMean = 0, keptFailures = 0, interiorMean = 0, interiorFailures = 0, occludedMean = 0;
  int64_t kept = 0, interior = 0, occluded = 0;
};

WarpError warpError(const ref::HostTensor& target, const ref::HostTensor& warped, const ref::HostTensor& dx,
                    const ref::HostTensor& dy, const ref::HostTensor& occlusion) {
  WarpError e;
  const int h = static_cast<int>(occlusion.dim(1)), w = static_cast<int>(occlusion.dim(2));
  const int64_t n = occlusion.count();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int64_t i = static_cast<int64_t>(y) * w + x;
      double err = 0;
      for (int c = 0; c < 3; ++c) err += std::abs(target.at(c * n + i) - warped.at(c * n + i)) / 3;
      if (occlusion.at(i) > 0.5) {
        e.occludedMean += err;
        ++e.occluded;
        continue;
      }
      e.keptMean += err;
      e.keptFailures += err > 40;
      ++e.kept;
      bool interior = true;
      for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1); ++v)
        for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1); ++u)
          interior &= at(occlusion, 0, v, u) < 0.5 && std::abs(at(dx, 0, v, u) - at(dx, 0, y, x)) < 0.5 &&
                      std::abs(at(dy, 0, v, u) - at(dy, 0, y, x)) < 0.5;
      if (!interior) continue;
      e.interiorMean += err;
      e.interiorFailures += err > 40;
      ++e.interior;
    }
  auto mean = [](double& sum, int64_t count) { sum /= static_cast<double>(std::max<int64_t>(count, 1)); };
  mean(e.keptMean, e.kept);
  mean(e.keptFailures, e.kept);
  mean(e.interiorMean, e.interior);
  mean(e.interiorFailures, e.interior);
  mean(e.occludedMean, e.occluded);
  return e;
}

// Warps `source` by the displacement (dx, dy) and compares with `target`.
WarpError warpCheck(const ref::HostTensor& target, const ref::HostTensor& source, const ref::HostTensor& dx, const ref::HostTensor& dy,
                    const ref::HostTensor& occlusion) {
  return warpError(target, align(source, dx, dy), dx, dy, occlusion);
}

std::ostream& operator<<(std::ostream& os, const WarpError& e) {
  return os << "kept " << e.kept << " px: mean " << e.keptMean << ", failures " << 100 * e.keptFailures << "%; interior " << e.interior
            << " px: mean " << e.interiorMean << ", failures " << 100 * e.interiorFailures << "%; occluded " << e.occluded
            << " px: mean " << e.occludedMean;
}

// What a ground-truth correspondence must achieve on albedo-only images.
void checkConsistent(const WarpError& e) {
  CHECK(e.keptMean < 3.0);
  CHECK(e.keptFailures < 0.02);
  CHECK(e.interior > e.kept * 0.7);
  CHECK(e.interiorMean < 2.0);
  CHECK(e.interiorFailures < 0.003);
}

SceneOptions smallScene(int frames = 5) {
  SceneOptions o;
  o.height = 96;
  o.width = 160;
  o.frames = frames;
  o.objects = 10;
  return o;
}

double fraction(const ref::HostTensor& mask) {
  double s = 0;
  for (float v : mask.data) s += v;
  return s / static_cast<double>(mask.count());
}

}  // namespace

TEST_CASE("a fronto-parallel plane: disparity f·B/Z and flow of a sideways rig are exact") {
  Scene scene;
  Rig& rig = scene.rig;
  rig.intrinsics = {40, 24, 50.0, 50.0, 19.5, 11.5};
  rig.baseline = 0.2;
  rig.motion.velocity = Vec3(0.1, 0, 0);  // the rig slides right by 0.1 m per frame
  Object wall;
  wall.shape = {Shape::Kind::Plane, Vec3()};
  wall.motion.start = {Mat3{}, Vec3(0, 0, 4)};  // z = 4 m, facing the rig
  wall.material.texture.kind = Texture::Kind::Flat;
  scene.objects.push_back(wall);
  const RenderedFrame f = renderFrame(scene, Effects::off(), 1, 3, 2);
  const double d = 50.0 * 0.2 / 4, u = -50.0 * 0.1 / 4;  // 2.5 px; 1.25 px to the left
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 40; ++x) {
      CHECK(at(f.disparity, 0, y, x) == doctest::Approx(d).epsilon(1e-6));
      CHECK(at(f.flowForward, 0, y, x) == doctest::Approx(u).epsilon(1e-6));
      CHECK(std::abs(at(f.flowForward, 1, y, x)) < 1e-9);
      CHECK(at(f.flowBackward, 0, y, x) == doctest::Approx(-u).epsilon(1e-6));
      // Nothing hides the wall; only pixels whose match falls off the image are occluded.
      CHECK(at(f.occlusionStereo, 0, y, x) == (x - d < 0 ? 1.f : 0.f));
      CHECK(at(f.occlusionForward, 0, y, x) == (x + u < 0 ? 1.f : 0.f));
      CHECK(at(f.occlusionBackward, 0, y, x) == (x - u > 39 ? 1.f : 0.f));
    }
  const RenderedFrame first = renderFrame(scene, Effects::off(), 0, 3, 1), last = renderFrame(scene, Effects::off(), 2, 3, 1);
  CHECK(first.flowBackward.data.empty());
  CHECK(!first.flowForward.data.empty());
  CHECK(last.flowForward.data.empty());
  CHECK(last.occlusionForward.data.empty());
}

TEST_CASE("an approaching rig and a moving sphere: flow and occlusion follow the geometry") {
  Scene scene;
  Rig& rig = scene.rig;
  rig.intrinsics = {64, 48, 60.0, 60.0, 31.5, 23.5};
  rig.baseline = 0.1;
  rig.motion.velocity = Vec3(0, 0, 0.5);  // towards the wall
  Object wall;
  wall.shape = {Shape::Kind::Plane, Vec3()};
  wall.motion.start = {Mat3{}, Vec3(0, 0, 5)};
  scene.objects.push_back(wall);
  Object ball;
  ball.shape = {Shape::Kind::Sphere, Vec3(0.5, 0, 0)};
  ball.motion.start = {Mat3{}, Vec3(0, 0, 3)};
  ball.motion.velocity = Vec3(0.2, 0, 0);
  scene.objects.push_back(ball);
  const RenderedFrame f = renderFrame(scene, Effects::off(), 0, 2, 2);
  // The wall corner pixel: the image expands about the principal point by Z/(Z − 0.5).
  const double gx = 0 - 31.5, gy = 0 - 23.5, s = 5.0 / 4.5;
  CHECK(at(f.disparity, 0, 0, 0) == doctest::Approx(60 * 0.1 / 5).epsilon(1e-6));
  CHECK(at(f.flowForward, 0, 0, 0) == doctest::Approx(gx * s - gx).epsilon(1e-6));
  CHECK(at(f.flowForward, 1, 0, 0) == doctest::Approx(gy * s - gy).epsilon(1e-6));
  // The front of the ball at the image centre: depth 2.5, then 2.0 m and 0.2 m to the right.
  // Pixel (31, 23) is half a pixel off the axis; check its depth through the disparity.
  const float dCentre = at(f.disparity, 0, 23, 31);
  CHECK(dCentre > 60 * 0.1 / 2.51f);
  CHECK(dCentre < 60 * 0.1 / 2.49f);
  CHECK(at(f.occlusionStereo, 0, 23, 31) == 0.f);
  CHECK(at(f.flowForward, 0, 23, 31) > 0);  // it moves right and grows
  // Wall points right of the ball, next to its silhouette, are hidden by it in the next
  // frame (the ball moves right over them) and in the right camera they are visible;
  // points just left of the ball are hidden from the right camera.
  int hiddenNext = 0, hiddenRight = 0;
  for (int x = 0; x < 64; ++x) {
    const bool wallPixel = at(f.disparity, 0, 23, x) < 60 * 0.1 / 4.9f;
    if (!wallPixel) continue;
    if (x > 31) hiddenNext += at(f.occlusionForward, 0, 23, x) > 0;
    if (x < 31) hiddenRight += at(f.occlusionStereo, 0, 23, x) > 0;
    if (x > 31) CHECK(at(f.occlusionStereo, 0, 23, x) == 0.f);
  }
  CHECK(hiddenNext > 0);
  CHECK(hiddenRight > 0);
}

TEST_CASE("warping the right image by the disparity reproduces the left image where not occluded") {
  for (uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const Scene scene = generateScene(smallScene(), seed);
    const RenderedFrame f = renderFrame(scene, Effects::off(), 2, 5, 2);
    const ref::HostTensor zero({1, f.disparity.dim(1), f.disparity.dim(2)}), dx = channel(f.disparity, 0, -1);
    const WarpError e = warpCheck(f.left, f.right, dx, zero, f.occlusionStereo);
    MESSAGE("seed " << seed << ": " << e);
    checkConsistent(e);
    CHECK(e.occluded > 0);
    CHECK(e.occludedMean > 4 * e.keptMean);
    // A disparity off by one pixel does not reproduce the image: the check can fail.
    ref::HostTensor shifted = dx;
    for (float& v : shifted.data) v -= 1;
    CHECK(warpCheck(f.left, f.right, shifted, zero, f.occlusionStereo).interiorMean > 2 * e.interiorMean);
  }
}

TEST_CASE("warping frame t+1 by the forward flow (and t−1 by the backward flow) reproduces frame t where not occluded") {
  for (uint64_t seed : {4u, 5u, 6u}) {
    CAPTURE(seed);
    const Scene scene = generateScene(smallScene(), seed);
    const RenderedFrame prev = renderFrame(scene, Effects::off(), 1, 5, 2), cur = renderFrame(scene, Effects::off(), 2, 5, 2),
                        next = renderFrame(scene, Effects::off(), 3, 5, 2);
    const WarpError fwd = warpCheck(cur.left, next.left, channel(cur.flowForward, 0), channel(cur.flowForward, 1), cur.occlusionForward);
    const WarpError bwd = warpCheck(cur.left, prev.left, channel(cur.flowBackward, 0), channel(cur.flowBackward, 1), cur.occlusionBackward);
    MESSAGE("seed " << seed << " forward: " << fwd);
    MESSAGE("seed " << seed << " backward: " << bwd);
    checkConsistent(fwd);
    checkConsistent(bwd);
    CHECK(fwd.occludedMean > 4 * fwd.keptMean);
    // Without the flow (identity warp) frame t+1 is a worse match.
    const ref::HostTensor zero({1, cur.left.dim(1), cur.left.dim(2)});
    CHECK(warpCheck(cur.left, next.left, zero, zero, cur.occlusionForward).interiorMean > 1.5 * fwd.interiorMean);
  }
}

TEST_CASE("photometric effects change the images, not the ground truth") {
  const Scene scene = generateScene(smallScene(), 7);
  const RenderedFrame clean = renderFrame(scene, Effects::off(), 2, 5, 2);
  Effects effects;
  effects.exposure = 0.2;
  const RenderedFrame real = renderFrame(scene, effects, 2, 5, 2);
  CHECK(real.disparity.data == clean.disparity.data);
  CHECK(real.flowForward.data == clean.flowForward.data);
  CHECK(real.occlusionStereo.data == clean.occlusionStereo.data);
  CHECK(real.left.data != clean.left.data);
  const ref::HostTensor zero({1, clean.disparity.dim(1), clean.disparity.dim(2)});
  const ref::HostTensor dx = channel(clean.disparity, 0, -1);
  const double cleanError = warpCheck(clean.left, clean.right, dx, zero, clean.occlusionStereo).keptMean;
  const double realError = warpCheck(real.left, real.right, dx, zero, real.occlusionStereo).keptMean;
  MESSAGE("stereo warp error: clean " << cleanError << ", with effects " << realError);
  CHECK(realError > cleanError + 1);
  // Sensor noise differs per frame and camera: two renders of a static scene differ.
  Scene still = scene;
  still.rig.motion = {};
  still.rig.shakeTranslation = still.rig.shakeRotation = Vec3();
  for (auto& o : still.objects) o.motion.velocity = o.motion.angularVelocity = Vec3();
  Effects noiseOnly = Effects::off();
  noiseOnly.noiseSigma = 3;
  const RenderedFrame a = renderFrame(still, noiseOnly, 0, 2, 2), b = renderFrame(still, noiseOnly, 1, 2, 2);
  double diff = 0;
  for (int64_t i = 0; i < a.left.count(); ++i) diff += std::abs(a.left.at(i) - b.left.at(i));
  diff /= static_cast<double>(a.left.count());
  CHECK(diff > 1.5);  // E|N(0,3) − N(0,3)| ≈ 3.4, less where clipped
  CHECK(diff < 5.0);
}

TEST_CASE("rendering is deterministic per seed and independent of the thread count") {
  const SceneOptions o = smallScene(3);
  const RenderedFrame a = renderFrame(generateScene(o, 11), Effects{}, 1, 3, 1);
  const RenderedFrame b = renderFrame(generateScene(o, 11), Effects{}, 1, 3, 2);
  const RenderedFrame c = renderFrame(generateScene(o, 12), Effects{}, 1, 3, 2);
  CHECK(a.left.data == b.left.data);
  CHECK(a.right.data == b.right.data);
  CHECK(a.disparity.data == b.disparity.data);
  CHECK(a.flowForward.data == b.flowForward.data);
  CHECK(a.flowBackward.data == b.flowBackward.data);
  CHECK(a.occlusionForward.data == b.occlusionForward.data);
  CHECK(a.left.data != c.left.data);
  CHECK(a.disparity.data != c.disparity.data);
}

TEST_CASE("generated scenes are closed and move: every pixel has depth, masks are partial") {
  for (uint64_t seed = 20; seed < 24; ++seed) {
    CAPTURE(seed);
    const RenderedFrame f = renderFrame(generateScene(smallScene(), seed), Effects{}, 2, 5, 2);
    bool allPositive = true;
    for (float d : f.disparity.data) allPositive &= std::isfinite(d) && d > 0;
    CHECK(allPositive);
    CHECK(fraction(f.occlusionStereo) > 0.005);
    CHECK(fraction(f.occlusionStereo) < 0.3);
    CHECK(fraction(f.occlusionForward) < 0.3);
    double motion = 0;
    for (float v : f.flowForward.data) motion += std::abs(v);
    CHECK(motion / static_cast<double>(f.flowForward.count()) > 0.05);
  }
}

namespace {

SceneOptions tinyScene() {
  SceneOptions o;
  o.height = 24;
  o.width = 40;
  o.frames = 3;
  o.objects = 4;
  return o;
}

DatasetOptions tinyDataset(const std::string& out, uint64_t seed) {
  DatasetOptions o;
  o.out = out;
  o.sequences = 2;
  o.seed = seed;
  o.scene = tinyScene();
  o.threads = 2;
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using test::errorOf;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the dataset writer and the synthetic loader round-trip every stream") {
  TempDir dir;
  const DatasetOptions options = tinyDataset(dir / "data", 5);
  writeDataset(options);
  const auto sequences = datasets::openSyntheticDataset(dir / "data");
  REQUIRE(sequences.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CAPTURE(i);
    const auto& seq = sequences[static_cast<size_t>(i)];
    CHECK(seq.name() == layout::sequenceName(i));
    CHECK(seq.frames() == 3);
    const Scene scene = generateScene(options.scene, sequenceSeed(5, i));
    const Intrinsics& k = scene.rig.intrinsics;
    CHECK(seq.camera().width == 40);
    CHECK(seq.camera().height == 24);
    CHECK(seq.camera().fx == k.fx);
    CHECK(seq.camera().cy == k.cy);
    CHECK(seq.camera().baseline == scene.rig.baseline);
    CHECK(seq.camera().focalBaseline() == doctest::Approx(k.fx * scene.rig.baseline));
    for (int t = 0; t < 3; ++t) {
      CAPTURE(t);
      const RenderedFrame f = renderFrame(scene, options.effects, t, 3, 1);
      ref::HostTensor rounded = f.left;
      for (float& v : rounded.data) v = std::round(v);
      CHECK(seq.left(t).data == rounded.data);
      CHECK(seq.left(t).shape == ocl::Shape{3, 24, 40});
      CHECK(seq.disparity(t).data == f.disparity.data);
      CHECK(seq.read(Stream::OcclusionStereo, t).data == f.occlusionStereo.data);
      if (t < 2) {
        CHECK(seq.flowForward(t).data == f.flowForward.data);
        CHECK(seq.read(Stream::OcclusionForward, t).data == f.occlusionForward.data);
      }
      if (t > 0) {
        CHECK(seq.flowBackward(t).data == f.flowBackward.data);
        CHECK(seq.read(Stream::OcclusionBackward, t).data == f.occlusionBackward.data);
      }
      const Pose pose = scene.rig.leftAt(t);
      CHECK(seq.pose(t)[3] == pose.t.x);
      CHECK(seq.pose(t)[5] == pose.R.m[1][1]);
    }
    CHECK(seq.readAll(Stream::FlowForward).shape == ocl::Shape{2, 2, 24, 40});
    CHECK(seq.readAll(Stream::Left).shape == ocl::Shape{3, 3, 24, 40});
    const ref::HostTensor valid = seq.validDisparity();
    CHECK(valid.shape == ocl::Shape{3, 1, 24, 40});
    CHECK(fraction(valid) == 1.0);
    CHECK_THROWS_AS(seq.flowForward(2), std::out_of_range);
    CHECK_THROWS_AS(seq.flowBackward(0), std::out_of_range);
  }
  // Sequences do not depend on how many are written; the directory is not overwritten
  // (unless asked to, and then replaced as a whole).
  DatasetOptions one = options;
  one.out = dir / "one";
  one.sequences = 1;
  writeDataset(one);
  CHECK(slurp(dir / "one/seq0000/left/000002.png") == slurp(dir / "data/seq0000/left/000002.png"));
  CHECK(contains(errorOf([&] { writeDataset(options); }), "data: exists and is not empty; give --overwrite"));
  one.out = options.out;
  one.overwrite = true;
  writeDataset(one);
  CHECK(fs::exists(dir / "data/seq0000"));
  CHECK_FALSE(fs::exists(dir / "data/seq0001"));
}

TEST_CASE("datasets are byte-identical per seed and differ between seeds") {
  TempDir dir;
  writeDataset(tinyDataset(dir / "a", 9));
  writeDataset(tinyDataset(dir / "b", 9));
  writeDataset(tinyDataset(dir / "c", 10));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), dir / "a");
    CHECK_MESSAGE(slurp(e.path()) == slurp(dir.path / "b" / rel), rel.string());
    ++files;
  }
  CHECK(files == 2 * (3 + 8 * 3 - 4));  // 3 text files and 3 frames of 8 streams, 4 flow files fewer
  CHECK(slurp(dir / "a/seq0000/left/000000.png") != slurp(dir / "c/seq0000/left/000000.png"));
  CHECK(slurp(dir / "a/seq0000/disparity/000001.pfm") != slurp(dir / "c/seq0000/disparity/000001.pfm"));
}

TEST_CASE("the synthetic loader names the file and the problem") {
  TempDir dir;
  DatasetOptions o = tinyDataset(dir / "data", 3);
  o.sequences = 1;
  writeDataset(o);
  const fs::path seq = dir.path / "data" / "seq0000";
  auto openError = [&] { return errorOf([&] { datasets::SyntheticSequence s(seq.string()); }); };
  REQUIRE(openError() == "(no error)");

  const std::string camera = slurp(seq / "camera.json");
  {
    std::ofstream(seq / "camera.json") << "{\"width\": 40, \"height\": 24, \"frames\": 3, \"fx\": 32}";
    const std::string e = openError();
    CHECK(contains(e, "camera.json"));
    CHECK(contains(e, "missing \"fy\""));
    std::ofstream(seq / "camera.json") << "{\"width\": 40, \"height\": 24 \"frames\": 3}";
    CHECK(contains(openError(), "not a JSON object of numbers"));
    std::ofstream(seq / "camera.json") << "{\"width\": 40, \"width\": 41}";
    CHECK(contains(openError(), "member \"width\" given twice"));
    std::ofstream(seq / "camera.json") << "{\"width\": 40.5}";
    CHECK(contains(openError(), "\"width\" must be a positive integer"));
    std::ofstream(seq / "camera.json") << camera;
  }
  {
    fs::rename(seq / "left/000001.png", dir / "moved.png");
    const std::string e = openError();
    CHECK(contains(e, "left"));
    CHECK(contains(e, "000001.png is missing"));
    fs::rename(dir / "moved.png", seq / "left/000001.png");
  }
  {
    fs::copy_file(seq / "left/000001.png", seq / "left/000003.png");
    CHECK(contains(openError(), "holds 4 .png files, expected 3"));
    fs::remove(seq / "left/000003.png");
  }
  {
    const std::string right = slurp(seq / "right/000000.png");
    io::writeImage8((seq / "right/000000.png").string(), ref::HostTensor({3, 24, 36}, 9.f));
    const std::string e = openError();
    CHECK(contains(e, "right/000000.png"));
    CHECK(contains(e, "size mismatch"));
    CHECK(contains(e, "24x36"));
    CHECK(contains(e, "24x40"));
    std::ofstream(seq / "right/000000.png", std::ios::binary) << right;
  }
  {
    // Later frames are checked when read.
    io::writePfm((seq / "disparity/000002.pfm").string(), ref::HostTensor({1, 20, 40}, 1.f));
    const datasets::SyntheticSequence s(seq.string());
    const std::string e = errorOf([&] { s.disparity(2); });
    CHECK(contains(e, "disparity/000002.pfm"));
    CHECK(contains(e, "size mismatch"));
    io::writeImage8((seq / "occlusion_stereo/000001.png").string(), ref::HostTensor({1, 24, 40}, 17.f));
    CHECK(contains(errorOf([&] { s.read(Stream::OcclusionStereo, 1); }), "holds 0 or 255, found 17"));
  }
  {
    std::ofstream(seq / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n";
    CHECK(contains(openError(), "1 poses, but camera.json says 3 frames"));
  }
  CHECK(contains(errorOf([&] { datasets::openSyntheticDataset((dir / "nothing").c_str()); }), "no such dataset directory"));
  fs::create_directories(dir / "empty");
  CHECK(contains(errorOf([&] { datasets::openSyntheticDataset(dir / "empty"); }), "holds no sequences"));
}

TEST_CASE("synth settings are checked with messages that say what is wrong") {
  CHECK(parseSize("64x128") == std::pair<int, int>{64, 128});
  CHECK(parseSize("720X1280") == std::pair<int, int>{720, 1280});
  for (const char* bad : {"64x", "x128", "64", "64x0", "-64x128", "64x128x3", "axb", ""}) {
    CAPTURE(bad);
    const std::string e = errorOf([&] { parseSize(bad); });
    CHECK(contains(e, "HxW"));
    CHECK(contains(e, "'" + std::string(bad) + "'"));
  }
  DatasetOptions o = tinyDataset("/tmp/never-written", 1);
  o.scene.frames = 0;
  CHECK(contains(errorOf([&] { validate(o); }), "at least 2 frames"));
  o.scene.frames = 3;
  o.sequences = 0;
  CHECK(contains(errorOf([&] { validate(o); }), "number of sequences"));
  o.sequences = 1;
  o.scene.baseline = -0.1;
  CHECK(contains(errorOf([&] { validate(o); }), "baseline must be positive metres, got -0.1"));
  o.scene.baseline = 0.1;
  o.effects.exposure = 2;
  CHECK(contains(errorOf([&] { validate(o); }), "exposure drift"));
  o.effects.exposure = 0;
  o.scene.height = 4;
  CHECK(contains(errorOf([&] { validate(o); }), "at least 8x8"));
  CHECK(!fs::exists("/tmp/never-written"));
}

namespace {

// build/tests/test_synth → build/bidacl.

// Exit status and combined output of the tool.
std::pair<int, std::string> runTool(const std::string& arguments) {
  const std::string command = test::bidaclPath().string() + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  char buffer[512];
  while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace

TEST_CASE("bidacl synth writes a loadable dataset and rejects bad arguments clearly") {
  REQUIRE(fs::exists(test::bidaclPath()));
  TempDir dir;
  const std::string out = dir / "cli";
  auto [code, output] = runTool("synth --out " + out + " --sequences 1 --frames 2 --size 16x24 --clean --seed 4");
  CHECK_MESSAGE(code == 0, output);
  CHECK(contains(output, "seq0000: 2 frames"));
  const auto seqs = datasets::openSyntheticDataset(out);
  REQUIRE(seqs.size() == 1);
  CHECK(seqs[0].left(1).shape == ocl::Shape{3, 16, 24});

  std::tie(code, output) = runTool("synth --out " + dir / "bad" + " --size 64x");
  CHECK(code == 1);
  CHECK(contains(output, "bidacl synth: error: synth: a size is HxW"));
  CHECK(contains(output, "got '64x'"));
  std::tie(code, output) = runTool("synth --out " + dir / "bad" + " --frames 0");
  CHECK(code == 1);
  CHECK(contains(output, "--frames: got '0', expected an integer in [2, 100000]"));
  std::tie(code, output) = runTool("synth --frames 3");
  CHECK(code == 1);
  CHECK(contains(output, "--out DIR is required"));
  std::tie(code, output) = runTool("synth --out " + dir / "bad" + " --frames three");
  CHECK(code == 1);
  CHECK(contains(output, "--frames: got 'three', expected an integer in [2, 100000]"));
  CHECK(!fs::exists(dir / "bad"));
}
