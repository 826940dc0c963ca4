#pragma once
#include <vector>

#include "net/reference/host_tensor.h"

namespace bidacl::output {

// One colour scale for a whole video, so colours do not flicker from frame to frame:
// either fixed, or percentiles of every valid value of every frame, kept as a
// histogram while frames stream past.
class ColourScale {
 public:
  // fixed range when lo < hi; else percentiles (e.g. 1 and 99) of the data.
  ColourScale(double lo, double hi, double lowPercentile = 1, double highPercentile = 99);
  void observe(const ref::HostTensor& disparity);
  // The range in effect (the fixed one, or from the histogram).
  std::pair<double, double> range() const;
  // Colour-maps a (1, H, W) map with the video's range (OpenCV TURBO, 8-bit BGR);
  // non-positive or non-finite values (invalid) are neutral grey.
  std::vector<unsigned char> colourise(const ref::HostTensor& disparity) const;

 private:
  double lo_, hi_, pLow_, pHigh_;
  static constexpr int kBins = 4096;
  double binWidth_ = 0.25;  // pixels of disparity per bin; grows when values exceed the range
  std::vector<double> histogram_;
  double count_ = 0;
  void widen(double maxValue);
};

}  // namespace bidacl::output
