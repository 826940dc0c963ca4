#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "net/reference/host_tensor.h"
#include "video/output/colour_scale.h"

namespace bidacl::output {

// The pieces the pictures of a run are made of (preview frames, x–t slices, the demo's
// comparison), all 8-bit BGR.

// (3, H, W) RGB 0..255 as an image.
cv::Mat toBgr(const ref::HostTensor& rgb);
// A (1, H, W) map in the scale's colours, invalid pixels neutral grey.
cv::Mat colourised(const ColourScale& scale, const ref::HostTensor& map);

// A vertical colour bar of the scale with labelled ticks: disparity in px, or depth in m
// (depth = focalBaseline / disparity) when focalBaseline > 0.
cv::Mat colourBar(const ColourScale& scale, int height, double focalBaseline = 0);

// Writes text into the image's top-left corner (or at `at`) on a dark box, scaled to the image.
void label(cv::Mat& image, const std::string& text, cv::Point at = {3, 3});

// Images side by side, separated by `gap` neutral pixels; shorter ones are padded below.
cv::Mat sideBySide(const std::vector<cv::Mat>& images, int gap = 4);
// Images one above the other, separated by `gap` neutral pixels; narrower ones are padded right.
cv::Mat stacked(const std::vector<cv::Mat>& images, int gap = 4);
// Pads to even width and height (video encoders want them).
cv::Mat evenSized(const cv::Mat& image);

// How many pixels each frame of an x–t slice takes: at least 4, and the slice at least
// 256 px high.
int sliceRowsPerFrame(int frames);
// A (frames, W) slice with each row repeated `rowsPerFrame` times.
cv::Mat stretchRows(const cv::Mat& slice, int rowsPerFrame);

// The neutral colour of gaps and invalid pixels.
const cv::Scalar& neutral();

}  // namespace bidacl::output
