#include "video/input/stereo_source.h"

#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "video/io/frame_list.h"
#include "video/io/image.h"

namespace bidacl::input {
namespace {

void requireSize(const ref::HostTensor& t, int h, int w, const std::string& what) {
  if (t.shape[1] != h || t.shape[2] != w)
    throw std::runtime_error(what + ": size " + std::to_string(t.shape[2]) + "x" + std::to_string(t.shape[1]) +
                             " differs from the first frame's " + std::to_string(w) + "x" + std::to_string(h));
}

// Left and right frames from two lists of image files (directories, or a dataset's files).
class FileListSource : public StereoSource {
 public:
  FileListSource(std::vector<std::string> left, std::vector<std::string> right, const std::string& leftWhat,
                 const std::string& rightWhat)
      : left_(std::move(left)), right_(std::move(right)) {
    if (left_.size() != right_.size())
      throw std::runtime_error(leftWhat + " holds " + std::to_string(left_.size()) + " frames but " + rightWhat +
                               " holds " + std::to_string(right_.size()));
    if (left_.empty()) throw std::runtime_error(leftWhat + " holds no frames");
    const auto first = io::readRgb(left_[0]);
    height_ = static_cast<int>(first.shape[1]);
    width_ = static_cast<int>(first.shape[2]);
  }
  int frameCount() const override { return static_cast<int>(left_.size()); }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override {
    auto l = io::readRgb(left_.at(i)), r = io::readRgb(right_.at(i));
    requireSize(l, height_, width_, left_[i]);
    requireSize(r, height_, width_, right_[i]);
    return {std::move(l), std::move(r)};
  }
  std::string frameName(int i) const override { return io::stem(left_.at(i)); }

 private:
  std::vector<std::string> left_, right_;
};

ref::HostTensor fromBgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  if (bgr.channels() == 1) cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB);
  else if (bgr.channels() == 4) cv::cvtColor(bgr, rgb, cv::COLOR_BGRA2RGB);
  else cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  const int h = rgb.rows, w = rgb.cols;
  ref::HostTensor t({3, h, w});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) t.data[(static_cast<size_t>(c) * h + y) * w + x] = rgb.at<cv::Vec3b>(y, x)[c];
  return t;
}

// Decodes a video sequentially; a read behind the decoder reopens the file (windows
// re-read a few frames, so a small cache makes that rare).
class VideoReader {
 public:
  explicit VideoReader(std::string path) : path_(std::move(path)) {
    if (!std::filesystem::exists(path_)) throw std::runtime_error(path_ + ": no such file");
    open();
    const double header = cap_.get(cv::CAP_PROP_FRAME_COUNT);
    // The container's count is only a claim: it is trusted once its last frame decodes.
    if (header >= 1 && header < 1e9 && lastFrameDecodes(static_cast<int>(header))) {
      count_ = static_cast<int>(header);
    } else {
      count_ = decodedFrames();
      if (header >= 1 && count_ > 0)
        throw std::runtime_error(path_ + ": the header says " + std::to_string(static_cast<long long>(header)) +
                                 " frames, the file decodes " + std::to_string(count_) + " (a truncated or damaged video)");
    }
    open();
    if (count_ <= 0) throw std::runtime_error(path_ + ": the video holds no frames");
  }
  int count() const { return count_; }
  const std::string& path() const { return path_; }
  cv::Mat frame(int i) {
    auto hit = cache_.find(i);
    if (hit != cache_.end()) return hit->second;
    if (i < next_) open();
    cv::Mat m;
    while (next_ <= i) {
      if (!cap_.read(m)) throw std::runtime_error(path_ + ": cannot decode frame " + std::to_string(next_));
      cache_[next_] = m.clone();
      if (cache_.size() > 64) cache_.erase(cache_.begin());
      ++next_;
    }
    return cache_.at(i);
  }

 private:
  bool lastFrameDecodes(int count) {
    cv::Mat m;
    return cap_.set(cv::CAP_PROP_POS_FRAMES, count - 1) && cap_.read(m) && !m.empty();
  }
  int decodedFrames() {
    open();
    int n = 0;
    cv::Mat m;
    while (cap_.read(m)) ++n;
    return n;
  }
  void open() {
    cap_.release();
    if (!cap_.open(path_)) throw std::runtime_error(path_ + ": cannot open the video");
    next_ = 0;
  }
  std::string path_;
  cv::VideoCapture cap_;
  int count_ = 0, next_ = 0;
  std::map<int, cv::Mat> cache_;
};

class SideBySideSource : public StereoSource {
 public:
  explicit SideBySideSource(const std::string& path) : video_(path) {
    const cv::Mat f = video_.frame(0);
    if (f.cols % 2 != 0)
      throw std::runtime_error(path + ": a side-by-side video needs an even width, got " + std::to_string(f.cols));
    height_ = f.rows;
    width_ = f.cols / 2;
  }
  int frameCount() const override { return video_.count(); }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override {
    const cv::Mat f = video_.frame(i);
    if (f.rows != height_ || f.cols != 2 * width_) throw std::runtime_error(video_.path() + ": frame size changes");
    return {fromBgr(f(cv::Rect(0, 0, width_, height_))), fromBgr(f(cv::Rect(width_, 0, width_, height_)))};
  }
  std::string frameName(int i) const override { return indexName(i); }
  static std::string indexName(int i) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%06d", i);
    return buf;
  }

 private:
  VideoReader video_;
};

class VideoPairSource : public StereoSource {
 public:
  VideoPairSource(const std::string& l, const std::string& r) : left_(l), right_(r) {
    if (left_.count() != right_.count())
      throw std::runtime_error(l + " holds " + std::to_string(left_.count()) + " frames but " + r + " holds " +
                               std::to_string(right_.count()));
    const cv::Mat a = left_.frame(0), b = right_.frame(0);
    if (a.size() != b.size())
      throw std::runtime_error(l + " and " + r + " differ in size (" + std::to_string(a.cols) + "x" +
                               std::to_string(a.rows) + " vs " + std::to_string(b.cols) + "x" + std::to_string(b.rows) + ")");
    height_ = a.rows;
    width_ = a.cols;
  }
  int frameCount() const override { return left_.count(); }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override {
    auto l = fromBgr(left_.frame(i)), r = fromBgr(right_.frame(i));
    requireSize(l, height_, width_, left_.path());
    requireSize(r, height_, width_, right_.path());
    return {std::move(l), std::move(r)};
  }
  std::string frameName(int i) const override { return SideBySideSource::indexName(i); }

 private:
  VideoReader left_, right_;
};

class SelectedSource : public StereoSource {
 public:
  SelectedSource(std::unique_ptr<StereoSource> s, FrameRange r, int h, int w) : source_(std::move(s)) {
    const int n = source_->frameCount();
    begin_ = r.begin;
    end_ = r.end < 0 ? n : r.end;
    if (begin_ < 0 || begin_ >= end_ || end_ > n)
      throw std::invalid_argument("--frames " + std::to_string(r.begin) + ":" + (r.end < 0 ? "" : std::to_string(r.end)) +
                                  " is outside the " + std::to_string(n) + " frames of the input");
    height_ = h > 0 ? h : source_->height();
    width_ = w > 0 ? w : source_->width();
  }
  int frameCount() const override { return end_ - begin_; }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override {
    if (i < 0 || i >= frameCount()) throw std::out_of_range("frame " + std::to_string(i) + " of " + std::to_string(frameCount()));
    auto pair = source_->read(begin_ + i);
    if (height_ != source_->height() || width_ != source_->width()) {
      pair.first = resizeImage(pair.first, height_, width_);
      pair.second = resizeImage(pair.second, height_, width_);
    }
    return pair;
  }
  std::string frameName(int i) const override { return source_->frameName(begin_ + i); }

 private:
  std::unique_ptr<StereoSource> source_;
  int begin_ = 0, end_ = 0;
};

}  // namespace

FrameRange FrameRange::parse(const std::string& text) {
  const auto colon = text.find(':');
  auto number = [&](const std::string& s, int fallback) {
    if (s.empty()) return fallback;
    size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || v < 0) throw std::invalid_argument("--frames expects A:B with frame numbers, got '" + text + "'");
    return v;
  };
  if (colon == std::string::npos) throw std::invalid_argument("--frames expects A:B (B exclusive), got '" + text + "'");
  const FrameRange r{number(text.substr(0, colon), 0), number(text.substr(colon + 1), -1)};
  if (r.end >= 0 && r.begin >= r.end)
    throw std::invalid_argument("--frames " + text + ": A must be below B (frames A to B-1), or B left empty");
  return r;
}

std::unique_ptr<StereoSource> openDirectories(const std::string& l, const std::string& r) {
  return std::make_unique<FileListSource>(io::listFrames(l), io::listFrames(r), l, r);
}
std::unique_ptr<StereoSource> openFileLists(std::vector<std::string> left, std::vector<std::string> right) {
  const std::string what = left.empty() ? std::string("the left file list") : "the left list (" + left[0] + " …)";
  return std::make_unique<FileListSource>(std::move(left), std::move(right), what, "the right list");
}
std::unique_ptr<StereoSource> openSideBySide(const std::string& v) { return std::make_unique<SideBySideSource>(v); }
std::unique_ptr<StereoSource> openVideoPair(const std::string& l, const std::string& r) {
  return std::make_unique<VideoPairSource>(l, r);
}
std::unique_ptr<StereoSource> select(std::unique_ptr<StereoSource> s, FrameRange r, int h, int w) {
  return std::make_unique<SelectedSource>(std::move(s), r, h, w);
}

ref::HostTensor resizeImage(const ref::HostTensor& image, int height, int width) {
  const int c = static_cast<int>(image.shape[0]), h = static_cast<int>(image.shape[1]), w = static_cast<int>(image.shape[2]);
  ref::HostTensor out({c, height, width});
  for (int ch = 0; ch < c; ++ch) {
    cv::Mat src(h, w, CV_32F, const_cast<float*>(&image.data[static_cast<size_t>(ch) * h * w]));
    cv::Mat dst(height, width, CV_32F, &out.data[static_cast<size_t>(ch) * height * width]);
    cv::resize(src, dst, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  }
  return out;
}

}  // namespace bidacl::input
