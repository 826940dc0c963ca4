#include "video/output/panels.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace bidacl::output {

const cv::Scalar& neutral() {
  static const cv::Scalar grey(128, 128, 128);
  return grey;
}

cv::Mat toBgr(const ref::HostTensor& rgb) {
  const int h = static_cast<int>(rgb.shape[1]), w = static_cast<int>(rgb.shape[2]);
  const size_t plane = static_cast<size_t>(h) * w;
  cv::Mat out(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      auto& px = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) px[2 - c] = cv::saturate_cast<uchar>(rgb.data[c * plane + i]);
    }
  return out;
}

cv::Mat colourised(const ColourScale& scale, const ref::HostTensor& map) {
  auto bgr = scale.colourise(map);
  return cv::Mat(static_cast<int>(map.shape[1]), static_cast<int>(map.shape[2]), CV_8UC3, bgr.data()).clone();
}

namespace {

// Text about 1/40 of the picture's height, readable at 160 rows and not huge at 1080.
double fontScale(int height) { return std::clamp(height / 600.0, 0.35, 0.7); }

// A tick's label with one decimal where the range is narrow enough to need it.
std::string tickText(double disparity, double focalBaseline, double range) {
  char buf[32];
  if (focalBaseline > 0) std::snprintf(buf, sizeof buf, "%.1f m", focalBaseline / disparity);
  else std::snprintf(buf, sizeof buf, range < 20 ? "%.1f px" : "%.0f px", disparity);
  return buf;
}

}  // namespace

cv::Mat colourBar(const ColourScale& scale, int height, double focalBaseline) {
  const auto [lo, hi] = scale.range();
  const double fs = fontScale(height);
  const std::string title = focalBaseline > 0 ? "depth" : "disparity";
  int baseline = 0;
  const int textHeight = cv::getTextSize("0", cv::FONT_HERSHEY_SIMPLEX, fs, 1, &baseline).height + baseline;
  // A title row, then the bar from hi at the top to lo at the bottom, inset by half a
  // label so the end labels fit; too low for labels (a video a few rows high), the bar alone.
  const bool labelled = height >= 5 * textHeight;
  const int barWidth = 12, margin = 5, top = labelled ? 2 * textHeight + 4 : 0;
  const int span = labelled ? height - textHeight / 2 - 3 - top : height;
  ref::HostTensor ramp({1, span, 1});
  for (int y = 0; y < span; ++y) ramp.data[y] = static_cast<float>(hi - (hi - lo) * y / std::max(span - 1, 1));
  const int tickWidth = cv::getTextSize(tickText(lo, focalBaseline, hi - lo) + "0", cv::FONT_HERSHEY_SIMPLEX, fs, 1, &baseline).width;
  const int titleWidth = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &baseline).width;
  cv::Mat bar(height, std::max(barWidth + 2 * margin + tickWidth, titleWidth + 2 * margin), CV_8UC3, cv::Scalar(32, 32, 32));
  cv::Mat strip;
  cv::resize(colourised(scale, ramp), strip, cv::Size(barWidth, span), 0, 0, cv::INTER_NEAREST);
  strip.copyTo(bar(cv::Rect(margin, top, barWidth, span)));
  if (!labelled) return bar;
  const cv::Scalar ink(230, 230, 230);
  cv::putText(bar, title, {margin, textHeight + 2}, cv::FONT_HERSHEY_SIMPLEX, fs, ink, 1, cv::LINE_AA);
  const int ticks = std::clamp(span / (3 * textHeight), 2, 6);
  for (int k = 0; k < ticks; ++k) {
    const int y = top + (span - 1) * k / (ticks - 1);
    const double v = hi - (hi - lo) * k / (ticks - 1);
    // The tick inside the bar's edge, so it does not read as a minus sign.
    cv::line(bar, {margin + barWidth - 4, y}, {margin + barWidth - 1, y}, cv::Scalar(0, 0, 0));
    cv::putText(bar, tickText(v, focalBaseline, hi - lo), {margin + barWidth + 4, y + textHeight / 2 - baseline / 2},
                cv::FONT_HERSHEY_SIMPLEX, fs, ink, 1, cv::LINE_AA);
  }
  return bar;
}

void label(cv::Mat& image, const std::string& text, cv::Point at) {
  if (at.x + 1 >= image.cols || at.y + 1 >= image.rows) return;
  const double fs = fontScale(image.rows);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &baseline);
  const cv::Rect box(at.x, at.y, std::min(size.width + 6, image.cols - at.x), std::min(size.height + baseline + 6, image.rows - at.y));
  cv::Mat roi = image(box);
  roi.convertTo(roi, -1, 0.35);
  cv::putText(image, text, {at.x + 3, at.y + 3 + size.height}, cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

namespace {

// Images along x (horizontal) or y, `gap` neutral pixels apart, padded across to the largest.
cv::Mat joined(const std::vector<cv::Mat>& images, int gap, bool horizontal) {
  int along = 0, across = 0;
  for (const auto& m : images) {
    along += (horizontal ? m.cols : m.rows) + (along > 0 ? gap : 0);
    across = std::max(across, horizontal ? m.rows : m.cols);
  }
  cv::Mat out = horizontal ? cv::Mat(across, along, CV_8UC3, neutral()) : cv::Mat(along, across, CV_8UC3, neutral());
  int at = 0;
  for (const auto& m : images) {
    m.copyTo(out(horizontal ? cv::Rect(at, 0, m.cols, m.rows) : cv::Rect(0, at, m.cols, m.rows)));
    at += (horizontal ? m.cols : m.rows) + gap;
  }
  return out;
}

}  // namespace

cv::Mat sideBySide(const std::vector<cv::Mat>& images, int gap) { return joined(images, gap, true); }

cv::Mat stacked(const std::vector<cv::Mat>& images, int gap) { return joined(images, gap, false); }

cv::Mat evenSized(const cv::Mat& image) {
  if (image.cols % 2 == 0 && image.rows % 2 == 0) return image;
  cv::Mat out;
  cv::copyMakeBorder(image, out, 0, image.rows % 2, 0, image.cols % 2, cv::BORDER_CONSTANT, neutral());
  return out;
}

int sliceRowsPerFrame(int frames) { return std::max(4, (256 + frames - 1) / std::max(frames, 1)); }

cv::Mat stretchRows(const cv::Mat& slice, int rowsPerFrame) {
  cv::Mat out;
  cv::resize(slice, out, cv::Size(slice.cols, slice.rows * rowsPerFrame), 0, 0, cv::INTER_NEAREST);
  return out;
}

}  // namespace bidacl::output
