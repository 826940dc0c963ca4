#include "video/synth/dataset_writer.h"

#include <chrono>
#include <filesystem>
#include <future>
#include <memory>
#include <stdexcept>

#include "video/io/atomic_file.h"
#include "video/io/flo.h"
#include "video/io/image.h"
#include "video/io/output_dir.h"
#include "video/io/pfm.h"
#include "video/synth/layout.h"
#include "video/synth/number_text.h"
#include "video/synth/rng.h"

namespace bidacl::synth {
namespace fs = std::filesystem;
using layout::Stream;

namespace {

void writeText(const std::string& path, const std::string& text) {
  io::AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

std::string cameraJson(const Rig& rig, int frames) {
  const Intrinsics& k = rig.intrinsics;
  return "{\n  \"width\": " + std::to_string(k.width) + ",\n  \"height\": " + std::to_string(k.height) +
         ",\n  \"frames\": " + std::to_string(frames) + ",\n  \"fx\": " + exactNumber(k.fx) + ",\n  \"fy\": " + exactNumber(k.fy) +
         ",\n  \"cx\": " + exactNumber(k.cx) + ",\n  \"cy\": " + exactNumber(k.cy) + ",\n  \"baseline\": " + exactNumber(rig.baseline) + "\n}\n";
}

std::string posesText(const Rig& rig, int frames) {
  std::string s;
  for (int t = 0; t < frames; ++t) {
    const Pose p = rig.leftAt(t);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) s += exactNumber(c < 3 ? p.R.m[r][c] : p.t[r]) + (r == 2 && c == 3 ? "\n" : " ");
  }
  return s;
}

std::string settingsJson(const DatasetOptions& o, int sequence) {
  const SceneOptions& s = o.scene;
  const Effects& e = o.effects;
  return "{\n  \"generator\": \"bidacl synth\",\n  \"seed\": " + std::to_string(o.seed) + ",\n  \"sequence\": " + std::to_string(sequence) +
         ",\n  \"focal\": " + exactNumber(s.focal) + ",\n  \"baseline\": " + exactNumber(s.baseline) + ",\n  \"speed\": " + exactNumber(s.speed) +
         ",\n  \"rotation\": " + exactNumber(s.rotation) + ",\n  \"shake\": " + exactNumber(s.shake) + ",\n  \"objects\": " + std::to_string(s.objects) +
         ",\n  \"object_speed\": " + exactNumber(s.objectSpeed) + ",\n  \"object_spin\": " + exactNumber(s.objectSpin) +
         ",\n  \"low_texture\": " + exactNumber(s.lowTexture) + ",\n  \"noise\": " + exactNumber(e.noiseSigma) + ",\n  \"exposure\": " + exactNumber(e.exposure) +
         ",\n  \"specular\": " + exactNumber(e.specular) + ",\n  \"shading\": " + (e.shading ? "true" : "false") + "\n}\n";
}

// Occlusion maps are stored as 0/255 PNGs.
ref::HostTensor to255(const ref::HostTensor& occlusion) {
  ref::HostTensor out = occlusion;
  for (float& v : out.data) v *= 255.f;
  return out;
}

void writeFrame(const std::string& dir, int t, const RenderedFrame& f) {
  auto path = [&](Stream s) {
    const auto& i = layout::info(s);
    return (fs::path(dir) / i.folder / layout::frameFile(t, i.extension)).string();
  };
  io::writeImage8(path(Stream::Left), f.left);
  io::writeImage8(path(Stream::Right), f.right);
  io::writePfm(path(Stream::Disparity), f.disparity);
  io::writeImage8(path(Stream::OcclusionStereo), to255(f.occlusionStereo));
  if (!f.flowForward.data.empty()) {
    io::writeFlo(path(Stream::FlowForward), f.flowForward);
    io::writeImage8(path(Stream::OcclusionForward), to255(f.occlusionForward));
  }
  if (!f.flowBackward.data.empty()) {
    io::writeFlo(path(Stream::FlowBackward), f.flowBackward);
    io::writeImage8(path(Stream::OcclusionBackward), to255(f.occlusionBackward));
  }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

uint64_t sequenceSeed(uint64_t seed, int index) { return hashCombine(seed, static_cast<uint64_t>(index)); }

std::pair<int, int> parseSize(const std::string& text, const std::string& what) {
  const size_t x = text.find_first_of("xX");
  auto positive = [](const std::string& s, int& v) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::stoi(s);
    return v > 0;
  };
  int h = 0, w = 0;
  if (x == std::string::npos || !positive(text.substr(0, x), h) || !positive(text.substr(x + 1), w))
    throw std::invalid_argument(what + ": a size is HxW, height and width in pixels as positive integers (e.g. 256x512), got '" + text + "'");
  return {h, w};
}

void validate(const DatasetOptions& o) {
  if (o.out.empty()) throw std::invalid_argument("synth: no output directory given");
  if (o.sequences < 1 || o.sequences > 10000)
    throw std::invalid_argument("synth: the number of sequences must be 1..10000, got " + std::to_string(o.sequences));
  validate(o.scene);
  const Effects& e = o.effects;
  if (!(e.noiseSigma >= 0 && e.noiseSigma <= 100)) throw std::invalid_argument("synth: the noise sigma must be 0..100 (0..255 image units), got " + shortNumber(e.noiseSigma));
  if (!(e.exposure >= 0 && e.exposure <= 0.5)) throw std::invalid_argument("synth: the exposure drift must be 0..0.5 (relative gain), got " + shortNumber(e.exposure));
  if (!(e.specular >= 0 && e.specular <= 10)) throw std::invalid_argument("synth: the specular strength must be 0..10, got " + shortNumber(e.specular));
}

SequenceReport writeSequence(const Scene& scene, const Effects& effects, int frames, const std::string& dir,
                             const std::string& settings, int threads) {
  SequenceReport report;
  report.name = fs::path(dir).filename().string();
  report.frames = frames;
  for (const auto& s : layout::streams()) fs::create_directories(fs::path(dir) / s.folder);
  writeText((fs::path(dir) / layout::kCamera).string(), cameraJson(scene.rig, frames));
  writeText((fs::path(dir) / layout::kPoses).string(), posesText(scene.rig, frames));
  writeText((fs::path(dir) / layout::kRender).string(), settings);
  // Encoding frame t overlaps rendering frame t+1.
  std::future<double> writing;
  for (int t = 0; t < frames; ++t) {
    const auto start = std::chrono::steady_clock::now();
    auto frame = std::make_shared<RenderedFrame>(renderFrame(scene, effects, t, frames, threads));
    report.renderSeconds += secondsSince(start);
    if (writing.valid()) report.writeSeconds += writing.get();
    writing = std::async(std::launch::async, [dir, t, frame] {
      const auto begin = std::chrono::steady_clock::now();
      writeFrame(dir, t, *frame);
      return secondsSince(begin);
    });
  }
  if (writing.valid()) report.writeSeconds += writing.get();
  return report;
}

void writeDataset(const DatasetOptions& o, const std::function<void(const SequenceReport&)>& progress) {
  validate(o);
  io::OutputDir out(o.out, o.overwrite);
  for (int i = 0; i < o.sequences; ++i) {
    const std::string name = layout::sequenceName(i);
    const Scene scene = generateScene(o.scene, sequenceSeed(o.seed, i));
    const std::string dir = out.path(name);
    fs::create_directories(dir);
    const SequenceReport r = writeSequence(scene, o.effects, o.scene.frames, dir, settingsJson(o, i), o.threads);
    if (progress) progress(r);
  }
  out.commit();
}

}  // namespace bidacl::synth
