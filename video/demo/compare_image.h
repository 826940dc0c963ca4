#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "net/reference/host_tensor.h"

namespace bidacl::demo {

// A disparity video (T, 1, H, W) and the title it gets in the picture.
struct Panel {
  std::string title;
  const ref::HostTensor* disparity;
};

// The demo's one picture: the left input at `frame` and each panel's disparity at that
// frame side by side, and below each the x–t slice of `row` (the row over every frame,
// time downwards), so flicker shows as streaks. One colour scale for all: the first
// panel's (the ground truth's), with its colour bar. left: (T, 3, H, W) RGB 0..255.
cv::Mat compareImage(const ref::HostTensor& left, const std::vector<Panel>& panels, int frame, int row);

}  // namespace bidacl::demo
