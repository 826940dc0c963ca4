#include "video/classic/sgbm.h"

#include "video/classic/grey.h"

#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace bidacl::classic {
int sgbmDisparityRange(int width, const SgbmParams& params) {
  if (params.maxDisparity > 0) return (params.maxDisparity + 15) / 16 * 16;
  return std::clamp((width / 4 + 15) / 16 * 16, 16, 256);
}

SgbmResult sgbm(const ref::HostTensor& left, const ref::HostTensor& right, const SgbmParams& params) {
  if (left.shape != right.shape)
    throw std::invalid_argument("sgbm: left " + ocl::shapeString(left.shape) + " and right " +
                                ocl::shapeString(right.shape) + " differ");
  const cv::Mat l = toGrey8(left, "sgbm"), r = toGrey8(right, "sgbm");
  const int range = sgbmDisparityRange(l.cols, params);
  const int bs = params.blockSize;
  // OpenCV asserts (and, inside its worker threads, may abort) on images that cannot hold
  // a block.
  if (l.cols <= bs || l.rows < bs)
    throw std::invalid_argument("sgbm: a " + std::to_string(l.cols) + "x" + std::to_string(l.rows) +
                                " image is too small for " + std::to_string(bs) + "-pixel blocks (width must exceed " +
                                std::to_string(bs) + ")");
  // OpenCV searches only pixels x ≥ range (it leaves the left border invalid). Both images
  // are padded on the left by the range, so a pixel at x is searched over every d: those
  // with d ≤ x match real pixels, those with d > x match the padding, which is a
  // mirror of the border (so textured content does not match it) and is refused below.
  cv::Mat lp, rp;
  cv::copyMakeBorder(l, lp, 0, 0, range, 0, cv::BORDER_REFLECT_101);
  cv::copyMakeBorder(r, rp, 0, 0, range, 0, cv::BORDER_REFLECT_101);
  // P1/P2 as OpenCV's documentation suggests for one channel; 3WAY is its fastest mode.
  auto matcher = cv::StereoSGBM::create(0, range, bs, 8 * bs * bs, 32 * bs * bs, 1, 63, 10, 100, 2,
                                        cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat fixed;
  matcher->compute(lp, rp, fixed);
  SgbmResult out{ref::HostTensor({1, l.rows, l.cols}), ref::HostTensor({1, l.rows, l.cols})};
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) {
      const short v = fixed.at<short>(y, x + range);  // disparity × 16; negative = invalid
      const size_t i = static_cast<size_t>(y) * l.cols + x;
      // A match in the padding (d > x) is a point outside the right image: not a match.
      if (v > 0 && v <= 16 * x) {
        out.disparity.data[i] = v / 16.f;
        out.valid.data[i] = 1.f;
      }
    }
  return out;
}

ref::HostTensor fillInvalid(const ref::HostTensor& disparity, const ref::HostTensor& valid) {
  if (disparity.shape != valid.shape || disparity.shape.size() != 3 || disparity.shape[0] != 1)
    throw std::invalid_argument("fillInvalid: disparity " + ocl::shapeString(disparity.shape) + " and mask " +
                                ocl::shapeString(valid.shape) + " must both be (1, H, W)");
  const int h = static_cast<int>(disparity.shape[1]), w = static_cast<int>(disparity.shape[2]);
  ref::HostTensor out = disparity;
  std::vector<bool> rowFilled(h, false);
  for (int y = 0; y < h; ++y) {
    float* row = &out.data[static_cast<size_t>(y) * w];
    const float* ok = &valid.data[static_cast<size_t>(y) * w];
    int x = 0;
    while (x < w) {
      if (ok[x] > 0.5f) {
        rowFilled[y] = true;
        ++x;
        continue;
      }
      int end = x;
      while (end < w && ok[end] <= 0.5f) ++end;
      const bool hasLeft = x > 0, hasRight = end < w;
      if (hasLeft || hasRight) {
        const float v = hasLeft && hasRight ? std::min(row[x - 1], row[end]) : hasLeft ? row[x - 1] : row[end];
        std::fill(row + x, row + end, v);
      }
      x = end;
    }
  }
  // Rows without a single valid pixel copy the nearest filled row.
  for (int y = 0; y < h; ++y) {
    if (rowFilled[y]) continue;
    int best = -1;
    for (int d = 1; d < h && best < 0; ++d) {
      if (y - d >= 0 && rowFilled[y - d]) best = y - d;
      else if (y + d < h && rowFilled[y + d]) best = y + d;
    }
    float* row = &out.data[static_cast<size_t>(y) * w];
    if (best < 0) std::fill(row, row + w, 0.f);
    else std::copy_n(&out.data[static_cast<size_t>(best) * w], w, row);
  }
  return out;
}

}  // namespace bidacl::classic
