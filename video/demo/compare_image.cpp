#include "video/demo/compare_image.h"

#include <opencv2/imgproc.hpp>

#include "video/output/colour_scale.h"
#include "video/output/panels.h"

namespace bidacl::demo {
namespace {

// Frame t of a (T, C, H, W) video as (C, H, W).
ref::HostTensor frameOf(const ref::HostTensor& video, int t) {
  const int64_t c = video.shape[1], h = video.shape[2], w = video.shape[3];
  const auto begin = video.data.begin() + static_cast<std::ptrdiff_t>(t * c * h * w);
  return ref::HostTensor({c, h, w}, std::vector<float>(begin, begin + c * h * w));
}

// Row `row` of every frame of a (T, C, H, W) video as (C, T, W).
ref::HostTensor sliceOf(const ref::HostTensor& video, int row) {
  const int64_t T = video.shape[0], c = video.shape[1], h = video.shape[2], w = video.shape[3];
  ref::HostTensor out({c, T, w});
  for (int64_t t = 0; t < T; ++t)
    for (int64_t k = 0; k < c; ++k)
      std::copy_n(&video.data[static_cast<size_t>(((t * c + k) * h + row) * w)], w, &out.data[static_cast<size_t>((k * T + t) * w)]);
  return out;
}

}  // namespace

cv::Mat compareImage(const ref::HostTensor& left, const std::vector<Panel>& panels, int frame, int row) {
  const int T = static_cast<int>(left.shape[0]), rowsPerFrame = output::sliceRowsPerFrame(T);
  output::ColourScale scale(0, 0);
  scale.observe(*panels.front().disparity);
  cv::Mat input = output::toBgr(frameOf(left, frame));
  cv::line(input, {0, row}, {input.cols - 1, row}, cv::Scalar(255, 255, 255));
  output::label(input, "input, frame " + std::to_string(frame));
  cv::Mat inputSlice = output::stretchRows(output::toBgr(sliceOf(left, row)), rowsPerFrame);
  output::label(inputSlice, "row " + std::to_string(row) + ", frames 0-" + std::to_string(T - 1) + " downwards");
  std::vector<cv::Mat> columns = {output::stacked({input, inputSlice})};
  for (const auto& p : panels) {
    cv::Mat map = output::colourised(scale, frameOf(*p.disparity, frame));
    output::label(map, p.title);
    cv::Mat slice = output::stretchRows(output::colourised(scale, sliceOf(*p.disparity, row)), rowsPerFrame);
    output::label(slice, p.title + ", row " + std::to_string(row));
    columns.push_back(output::stacked({map, slice}));
  }
  columns.push_back(output::colourBar(scale, columns.front().rows));
  return output::sideBySide(columns);
}

}  // namespace bidacl::demo
