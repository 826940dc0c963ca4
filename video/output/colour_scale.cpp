#include "video/output/colour_scale.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace bidacl::output {

ColourScale::ColourScale(double lo, double hi, double pl, double ph)
    : lo_(lo), hi_(hi), pLow_(pl), pHigh_(ph), histogram_(kBins, 0.0) {}

void ColourScale::widen(double maxValue) {
  while (maxValue >= binWidth_ * kBins) {
    // Merge pairs of bins: the same histogram at half the resolution.
    for (int b = 0; b < kBins / 2; ++b) histogram_[b] = histogram_[2 * b] + histogram_[2 * b + 1];
    std::fill(histogram_.begin() + kBins / 2, histogram_.end(), 0.0);
    binWidth_ *= 2;
  }
}

void ColourScale::observe(const ref::HostTensor& d) {
  if (lo_ < hi_) return;
  for (float v : d.data) {
    if (!(v > 0) || !std::isfinite(v)) continue;
    widen(v);
    histogram_[static_cast<size_t>(v / binWidth_)] += 1;
    count_ += 1;
  }
}

std::pair<double, double> ColourScale::range() const {
  if (lo_ < hi_) return {lo_, hi_};
  if (count_ == 0) return {0, 1};
  auto percentile = [&](double p) {
    const double target = count_ * p / 100.0;
    double acc = 0;
    for (int b = 0; b < kBins; ++b) {
      acc += histogram_[b];
      if (acc > 0 && acc >= target) return (b + 0.5) * binWidth_;
    }
    return kBins * binWidth_;
  };
  double a = percentile(pLow_), b = percentile(pHigh_);
  if (b <= a) b = a + binWidth_;
  return {a, b};
}

std::vector<unsigned char> ColourScale::colourise(const ref::HostTensor& d) const {
  const int h = static_cast<int>(d.shape[1]), w = static_cast<int>(d.shape[2]);
  const auto [a, b] = range();
  cv::Mat grey(h, w, CV_8UC1), invalid(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = d.data[static_cast<size_t>(y) * w + x];
      const bool bad = !(v > 0) || !std::isfinite(v);
      invalid.at<uchar>(y, x) = bad ? 255 : 0;
      grey.at<uchar>(y, x) = bad ? 0 : cv::saturate_cast<uchar>(255.0 * (v - a) / (b - a));
    }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(128, 128, 128), invalid);  // neutral: no colour of the scale
  return std::vector<unsigned char>(colour.data, colour.data + colour.total() * 3);
}

}  // namespace bidacl::output
