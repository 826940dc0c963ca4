#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <mutex>
#include <string>
#include <vector>

#include "net/reference/host_tensor.h"
#include "video/io/output_dir.h"
#include "video/output/camera.h"
#include "video/output/colour_scale.h"

namespace bidacl::output {

struct OutputOptions {
  std::string dir;
  bool overwrite = false;  // replace a non-empty existing dir (io::OutputDir)
  bool pfm = true;        // <name>.pfm: float disparity (pixels)
  bool png16 = false;     // <name>.png: KITTI 16-bit (disparity·256)
  bool npy = false;       // disparity.npy: every frame stacked, (T, H, W) float32 (assembled at the end)
  bool depth = false;     // depth/<name>.pfm: metres, from `camera`
  Camera camera;
  bool preview = false;   // preview.mp4: input beside disparity, one colour scale for the whole video, a colour bar
                          // (depth in m when `depth`), the frame number, invalid pixels grey
  double previewFps = 10;
  double rangeLow = 0, rangeHigh = 0;  // fixed colour range when low < high, else percentiles 1–99
  std::vector<int> sliceRows;          // slice_row<r>.png: row r of every frame stacked over time,
                                       // beside the input's row, each frame output::sliceRowsPerFrame px tall
  bool confidence = false;             // confidence/<name>.png: per-pixel confidence, 8-bit (255 = 1)
  bool ply = false;                    // cloud/<name>.ply
  double plyEdgeThreshold = 0.05;
};

// Everything a run writes, frame by frame, into a directory that appears only when the
// run completes (io::OutputDir). write() may be called from several threads, for
// different frames, in any order; finish() writes what needs the whole video.
class OutputSet {
 public:
  OutputSet(OutputOptions options, int frames, int height, int width);
  // disparity: (1, H, W) positive pixels at the input resolution; left: (3, H, W).
  void write(int index, const std::string& name, const ref::HostTensor& left, const ref::HostTensor& disparity);
  // confidence: (1, H, W) in [0, 1], at the input resolution.
  void writeConfidence(const std::string& name, const ref::HostTensor& confidence);
  // Writes the preview and slices and moves the directory into place.
  void finish();
  const OutputOptions& options() const { return options_; }

 private:
  // Without PFM outputs, the preview and the stack read the frames back from a cache.
  bool needsCache() const;
  std::string framePath(int index) const;
  std::string leftPath(int index) const;
  void writePreview(double depthScale);
  void writeSlice(size_t k, double depthScale);
  OutputOptions options_;
  int frames_, height_, width_;
  io::OutputDir dir_;
  std::mutex mutex_;
  ColourScale scale_;
  std::vector<bool> written_;
  std::vector<std::string> names_;
  std::vector<std::vector<float>> sliceData_;  // per row: frames × width
  std::vector<cv::Mat> sliceInput_;            // per row: the input's row of each frame, frames × width BGR
};

}  // namespace bidacl::output
