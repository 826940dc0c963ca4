#include "video/datasets/synthetic.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "net/checkpoint/json.h"
#include "video/io/disparity_file.h"
#include "video/io/flo.h"
#include "video/io/frame_list.h"
#include "video/io/image.h"
#include "video/io/pfm.h"

namespace bidacl::datasets {
namespace fs = std::filesystem;
using synth::layout::Stream;

namespace {

std::string readText(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// camera.json is one flat object of numbers; anything else is an error here.
std::map<std::string, double> readNumberObject(const std::string& path) {
  const std::string text = readText(path);
  checkpoint::Json doc;
  try {
    doc = checkpoint::parseJson(text.data(), text.size());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": not a JSON object of numbers: " + e.what());
  }
  if (!doc.is_object()) throw std::runtime_error(path + ": not a JSON object of numbers");
  std::map<std::string, double> values;
  for (const auto& [key, v] : doc.items()) {
    if (!v.is_number()) throw std::runtime_error(path + ": the value of \"" + key + "\" is not a number");
    values[key] = v.get<double>();
  }
  return values;
}

StereoCamera readCamera(const std::string& path, int& frames) {
  const auto v = readNumberObject(path);
  auto get = [&](const char* key) {
    auto it = v.find(key);
    if (it == v.end()) throw std::runtime_error(path + ": missing \"" + key + "\"");
    return it->second;
  };
  auto count = [&](const char* key) {
    const double x = get(key);
    if (x < 1 || x > 1e6 || x != std::floor(x))
      throw std::runtime_error(path + ": \"" + key + "\" must be a positive integer, got " + std::to_string(x));
    return static_cast<int>(x);
  };
  auto positive = [&](const char* key) {
    const double x = get(key);
    if (!(x > 0)) throw std::runtime_error(path + ": \"" + key + "\" must be positive, got " + std::to_string(x));
    return x;
  };
  StereoCamera c;
  c.width = count("width");
  c.height = count("height");
  frames = count("frames");
  c.fx = positive("fx");
  c.fy = positive("fy");
  c.cx = get("cx");
  c.cy = get("cy");
  c.baseline = positive("baseline");
  return c;
}

std::vector<std::array<double, 12>> readPoses(const std::string& path, int frames) {
  std::istringstream in(readText(path));
  std::vector<std::array<double, 12>> poses;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    std::array<double, 12> p{};
    for (double& x : p)
      if (!(fields >> x) || !std::isfinite(x))
        throw std::runtime_error(path + ": line " + std::to_string(poses.size() + 1) + " is not 12 numbers ([R | t] row-major)");
    std::string extra;
    if (fields >> extra) throw std::runtime_error(path + ": line " + std::to_string(poses.size() + 1) + " has more than 12 numbers");
    poses.push_back(p);
  }
  if (static_cast<int>(poses.size()) != frames)
    throw std::runtime_error(path + ": " + std::to_string(poses.size()) + " poses, but camera.json says " + std::to_string(frames) + " frames");
  return poses;
}

ref::HostTensor readOcclusion(const std::string& path) {
  const cv::Mat m = io::readImage(path);
  if (m.depth() != CV_8U || m.channels() != 1) throw std::runtime_error(path + ": an occlusion map must be an 8-bit grey PNG");
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const uchar v = m.at<uchar>(y, x);
      if (v != 0 && v != 255)
        throw std::runtime_error(path + ": an occlusion map holds 0 or 255, found " + std::to_string(v) + " at x=" +
                                 std::to_string(x) + " y=" + std::to_string(y));
      out.data[static_cast<size_t>(y) * m.cols + x] = v ? 1.f : 0.f;
    }
  return out;
}

std::string sizeText(int64_t h, int64_t w) { return std::to_string(h) + "x" + std::to_string(w); }

}  // namespace

SyntheticSequence::SyntheticSequence(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  if (!fs::is_directory(dir_)) throw std::runtime_error(dir_ + ": no such sequence directory");
  camera_ = readCamera((fs::path(dir_) / synth::layout::kCamera).string(), frames_);
  poses_ = readPoses((fs::path(dir_) / synth::layout::kPoses).string(), frames_);
  for (const auto& s : synth::layout::streams()) {
    const std::string folder = (fs::path(dir_) / s.folder).string();
    const int first = s.firstFrame, last = frames_ - 1 - s.skipLast;
    if (last < first) continue;
    const auto files = io::listFrames(folder, {s.extension});
    for (int t = first; t <= last; ++t)
      if (!fs::exists(path(s.stream, t)))
        throw std::runtime_error(folder + ": frame " + synth::layout::frameFile(t, s.extension) + " is missing (camera.json says " +
                                 std::to_string(frames_) + " frames, so " + synth::layout::frameFile(first, s.extension) + " .. " +
                                 synth::layout::frameFile(last, s.extension) + ")");
    if (static_cast<int>(files.size()) != last - first + 1)
      throw std::runtime_error(folder + ": holds " + std::to_string(files.size()) + " " + s.extension + " files, expected " +
                               std::to_string(last - first + 1) + " (camera.json says " + std::to_string(frames_) + " frames)");
  }
  // A size mismatch shows up on the first frame already; later frames are checked as read.
  for (Stream s : {Stream::Left, Stream::Right, Stream::Disparity}) read(s, 0);
}

std::string SyntheticSequence::name() const { return fs::path(dir_).filename().string(); }

const std::array<double, 12>& SyntheticSequence::pose(int t) const {
  if (t < 0 || t >= frames_) throw std::out_of_range(dir_ + ": no pose for frame " + std::to_string(t) + " of " + std::to_string(frames_));
  return poses_[static_cast<size_t>(t)];
}

std::string SyntheticSequence::path(Stream stream, int t) const {
  const auto& s = synth::layout::info(stream);
  return (fs::path(dir_) / s.folder / synth::layout::frameFile(t, s.extension)).string();
}

ref::HostTensor SyntheticSequence::read(Stream stream, int t) const {
  const auto& s = synth::layout::info(stream);
  const int last = frames_ - 1 - s.skipLast;
  if (t < s.firstFrame || t > last)
    throw std::out_of_range(dir_ + "/" + s.folder + ": no frame " + std::to_string(t) + " (frames " + std::to_string(s.firstFrame) + ".." +
                            std::to_string(last) + ")");
  const std::string file = path(stream, t);
  ref::HostTensor out;
  switch (stream) {
    case Stream::Left:
    case Stream::Right: out = io::readRgb(file); break;
    case Stream::Disparity: out = io::readPfm(file); break;
    case Stream::FlowForward:
    case Stream::FlowBackward: out = io::readFlo(file); break;
    case Stream::OcclusionStereo:
    case Stream::OcclusionForward:
    case Stream::OcclusionBackward: out = readOcclusion(file); break;
  }
  // The ground truth is exact and dense: a non-finite value is damage, not a marker.
  if (stream == Stream::Disparity || stream == Stream::FlowForward || stream == Stream::FlowBackward)
    io::requireFinite(out, file);
  if (out.dim(0) != s.channels)
    throw std::runtime_error(file + ": has " + std::to_string(out.dim(0)) + " channels, " + s.folder + " frames have " + std::to_string(s.channels));
  if (out.dim(1) != camera_.height || out.dim(2) != camera_.width)
    throw std::runtime_error(file + ": size mismatch: the file is " + sizeText(out.dim(1), out.dim(2)) + " (HxW), camera.json says " +
                             sizeText(camera_.height, camera_.width));
  return out;
}

ref::HostTensor SyntheticSequence::readAll(Stream stream) const {
  const auto& s = synth::layout::info(stream);
  const int first = s.firstFrame, n = frames_ - s.skipLast - first;
  const size_t frameSize = static_cast<size_t>(s.channels) * camera_.height * camera_.width;
  ref::HostTensor all({n, s.channels, camera_.height, camera_.width});
  for (int i = 0; i < n; ++i) {
    const ref::HostTensor f = read(stream, first + i);
    std::copy(f.data.begin(), f.data.end(), all.data.begin() + static_cast<std::ptrdiff_t>(i * frameSize));
  }
  return all;
}

ref::HostTensor SyntheticSequence::validDisparity() const {
  ref::HostTensor valid = readAll(Stream::Disparity);
  for (float& v : valid.data) v = std::isfinite(v) && v > 0 ? 1.f : 0.f;
  return valid;
}

std::vector<SyntheticSequence> openSyntheticDataset(const std::string& root) {
  if (!fs::is_directory(root)) throw std::runtime_error(root + ": no such dataset directory");
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory() && fs::exists(e.path() / synth::layout::kCamera)) dirs.push_back(e.path().string());
  if (dirs.empty()) throw std::runtime_error(root + ": holds no sequences (subdirectories with a " + synth::layout::kCamera + ")");
  std::sort(dirs.begin(), dirs.end(), io::naturalLess);
  std::vector<SyntheticSequence> out;
  out.reserve(dirs.size());
  for (const auto& d : dirs) out.emplace_back(d);
  return out;
}

}  // namespace bidacl::datasets
