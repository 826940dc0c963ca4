#include "video/output/output_set.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "video/io/image.h"
#include "video/io/npy.h"
#include "video/io/pfm.h"
#include "video/output/panels.h"
#include "video/output/point_cloud.h"

namespace bidacl::output {
namespace fs = std::filesystem;

OutputSet::OutputSet(OutputOptions options, int frames, int height, int width)
    : options_(std::move(options)),
      frames_(frames),
      height_(height),
      width_(width),
      dir_(options_.dir, options_.overwrite),
      scale_(options_.rangeLow, options_.rangeHigh),
      written_(frames, false),
      names_(frames),
      sliceData_(options_.sliceRows.size(), std::vector<float>(static_cast<size_t>(frames) * width, 0.f)) {
  for (size_t k = 0; k < options_.sliceRows.size(); ++k) sliceInput_.emplace_back(frames, width, CV_8UC3, neutral());
  for (int r : options_.sliceRows)
    if (r < 0 || r >= height)
      throw std::invalid_argument("--slice-rows: row " + std::to_string(r) + " is outside the " + std::to_string(height) +
                                  " rows of the video");
  if ((options_.depth || options_.ply) && !options_.camera.valid())
    throw std::invalid_argument("depth and point-cloud outputs need --focal and --baseline, or --calibration");
  if (options_.depth) fs::create_directory(dir_.path("depth"));
  if (options_.ply) fs::create_directory(dir_.path("cloud"));
  if (options_.confidence) fs::create_directory(dir_.path("confidence"));
  if (needsCache() || options_.preview) fs::create_directory(dir_.path(".frame-cache"));
}

bool OutputSet::needsCache() const { return (options_.preview || options_.npy) && !options_.pfm; }

std::string OutputSet::leftPath(int index) const {
  char buf[40];
  std::snprintf(buf, sizeof buf, ".frame-cache/left%06d.png", index);
  return dir_.path(buf);
}

std::string OutputSet::framePath(int index) const {
  if (options_.pfm) return dir_.path(names_[index] + ".pfm");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d.pfm", index);
  return dir_.path(std::string(".frame-cache/") + buf);
}

void OutputSet::write(int index, const std::string& name, const ref::HostTensor& left, const ref::HostTensor& d) {
  if (index < 0 || index >= frames_) throw std::out_of_range("output frame " + std::to_string(index));
  if (d.shape != ocl::Shape{1, height_, width_})
    throw std::invalid_argument("output frame " + name + ": disparity " + ocl::shapeString(d.shape) + " is not (1, " +
                                std::to_string(height_) + ", " + std::to_string(width_) + ")");
  if (options_.pfm) io::writePfm(dir_.path(name + ".pfm"), d);
  if (options_.png16) io::writeDisparityPng16(dir_.path(name + ".png"), d);
  if (options_.depth) {
    ref::HostTensor depth(d.shape);
    for (size_t i = 0; i < d.data.size(); ++i)
      depth.data[i] = d.data[i] > 0 ? static_cast<float>(options_.camera.focalBaseline() / d.data[i]) : 0.f;
    io::writePfm(dir_.path("depth/" + name + ".pfm"), depth);
  }
  if (options_.ply) writePointCloud(dir_.path("cloud/" + name + ".ply"), left, d, options_.camera, options_.plyEdgeThreshold);
  std::unique_lock<std::mutex> lock(mutex_);
  names_[index] = name;
  lock.unlock();
  if (needsCache()) io::writePfm(framePath(index), d);
  // The preview shows each frame beside its input, once the video's colour range is known.
  const cv::Mat input = options_.preview || !options_.sliceRows.empty() ? toBgr(left) : cv::Mat();
  if (options_.preview) io::writeEncoded(leftPath(index), input);
  lock.lock();
  if (written_[index]) throw std::logic_error("output frame " + name + " written twice");
  written_[index] = true;
  scale_.observe(d);
  for (size_t k = 0; k < options_.sliceRows.size(); ++k) {
    std::copy_n(&d.data[static_cast<size_t>(options_.sliceRows[k]) * width_], width_,
                &sliceData_[k][static_cast<size_t>(index) * width_]);
    input.row(options_.sliceRows[k]).copyTo(sliceInput_[k].row(index));
  }
}

void OutputSet::writeConfidence(const std::string& name, const ref::HostTensor& c) {
  if (!options_.confidence) return;
  if (c.shape != ocl::Shape{1, height_, width_})
    throw std::invalid_argument("confidence of frame " + name + ": " + ocl::shapeString(c.shape) + " is not (1, " +
                                std::to_string(height_) + ", " + std::to_string(width_) + ")");
  ref::HostTensor scaled(c.shape);
  for (size_t i = 0; i < c.data.size(); ++i) scaled.data[i] = 255.f * std::clamp(c.data[i], 0.f, 1.f);
  io::writeImage8(dir_.path("confidence/" + name + ".png"), scaled);
}

void OutputSet::finish() {
  for (int i = 0; i < frames_; ++i)
    if (!written_[i]) throw std::logic_error("output frame " + std::to_string(i) + " was never written");
  const double depthScale = options_.depth ? options_.camera.focalBaseline() : 0;
  if (options_.preview) writePreview(depthScale);
  if (options_.npy) {
    std::vector<float> stack(static_cast<size_t>(frames_) * height_ * width_);
    for (int i = 0; i < frames_; ++i) {
      const auto d = io::readPfm(framePath(i));
      std::copy(d.data.begin(), d.data.end(), stack.begin() + static_cast<size_t>(i) * height_ * width_);
    }
    io::writeNpy(dir_.path("disparity.npy"), {frames_, height_, width_}, stack.data());
  }
  fs::remove_all(dir_.path(".frame-cache"));
  for (size_t k = 0; k < options_.sliceRows.size(); ++k) writeSlice(k, depthScale);
  dir_.commit();
}

void OutputSet::writePreview(double depthScale) {
  const std::string path = dir_.path("preview.mp4");
  const cv::Mat bar = colourBar(scale_, height_, depthScale);
  cv::VideoWriter video;
  for (int i = 0; i < frames_; ++i) {
    cv::Mat map = colourised(scale_, io::readPfm(framePath(i)));
    label(map, "frame " + std::to_string(i));
    const cv::Mat frame = evenSized(sideBySide({cv::imread(leftPath(i)), map, bar}));
    if (i == 0 && !video.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), options_.previewFps, frame.size()))
      throw std::runtime_error(path + ": cannot open an MP4 writer (OpenCV built without FFmpeg?)");
    video.write(frame);
  }
  video.release();
}

void OutputSet::writeSlice(size_t k, double depthScale) {
  const int row = options_.sliceRows[k], rowsPerFrame = sliceRowsPerFrame(frames_);
  cv::Mat input = stretchRows(sliceInput_[k], rowsPerFrame);
  cv::Mat map = stretchRows(colourised(scale_, ref::HostTensor({1, frames_, width_}, sliceData_[k])), rowsPerFrame);
  label(input, "input, row " + std::to_string(row));
  label(map, "frames 0-" + std::to_string(frames_ - 1) + ", top to bottom");
  const cv::Mat image = sideBySide({input, map, colourBar(scale_, input.rows, depthScale)});
  io::writeEncoded(dir_.path("slice_row" + std::to_string(row) + ".png"), image);
}

}  // namespace bidacl::output
