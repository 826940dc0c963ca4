// Dynamic Replica (the release's DynamicReplicaDataset):
//   ROOT/<split>/frame_annotations_<split>.jgz   gzip JSON: a list of frame annotations
//     (PyTorch3D Implicitron FrameAnnotation + camera_name), one per frame and view:
//     {"sequence_name", "frame_number", "camera_name": "left"|"right",
//      "image": {"path", "size": [H, W]}, "depth": {"path", ...},
//      "viewpoint": {"R", "T", "focal_length", "principal_point", "intrinsics_format"},
//      "flow_forward": {"path"} | "path", "flow_forward_mask": ..., ...}
//   paths are relative to ROOT/<split>; depth is a float16 PNG (.geometric.png, metres).
// f·B comes from the first left and right viewpoints as the release's
// depth2disparity_scale computes it through PyTorch3D's OpenCV conversion: fx in pixels
// (focal_length[0]·W/2 for ndc_norm_image_bounds, ·min(W,H)/2 for ndc_isotropic) times
// the baseline T_right[0] − T_left[0] (OpenCV tvec = PyTorch3D T with x, y negated).
// Disparity = f·B / depth, valid = |d| < 512 and d ≠ 0 (decode.h, Dense).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "video/datasets/decode.h"
#include "video/datasets/dynamic_replica_annotations.h"
#include "video/datasets/loaders.h"
#include "video/io/gzip.h"

namespace bidacl::datasets::loaders {
namespace fs = std::filesystem;

namespace {

// In float32, as PyTorch computes it.
float fxPixels(const DynamicReplicaFrame& f, const std::string& file, const std::string& where) {
  const auto focal = static_cast<float>(f.focal);
  if (f.intrinsicsFormat == "ndc_norm_image_bounds") return focal * (static_cast<float>(f.width) / 2.f);
  if (f.intrinsicsFormat == "ndc_isotropic") return focal * (static_cast<float>(std::min(f.width, f.height)) / 2.f);
  throw std::runtime_error(file + ": " + where + ": unknown intrinsics_format '" + f.intrinsicsFormat + "'");
}

class DynamicReplicaSequence : public ImageListSequence {
 public:
  DynamicReplicaSequence(std::string name, std::vector<std::string> left, std::vector<std::string> right,
                         std::vector<std::string> depth, std::vector<std::string> flow, std::vector<std::string> flowMask,
                         double focalBaseline)
      : ImageListSequence(std::move(name), std::move(left), std::move(right), focalBaseline),
        depth_(std::move(depth)), flow_(std::move(flow)), flowMask_(std::move(flowMask)) {}

  DisparityTruth groundTruth(int t) const override {
    checkFrame(t, frames(), "ground truth");
    const std::string& file = depth_[static_cast<size_t>(t)];
    const ref::HostTensor depth = readFloat16Png(file);
    requireShape(depth, 1, height_, width_, file, "the depth");
    return disparityFromDepth(depth, focalBaseline(), DepthValidity::Dense);
  }
  bool hasGroundTruthFlow() const override { return !flow_.empty(); }
  ref::HostTensor groundTruthFlow(int t) const override {
    if (flow_.empty()) return Sequence::groundTruthFlow(t);
    checkFrame(t, frames() - 1, "forward flow");
    const auto i = static_cast<size_t>(t);
    ref::HostTensor flow = readDynamicReplicaFlow(flow_[i], flowMask_[i]);
    requireShape(flow, 2, height_, width_, flow_[i], "the flow (half its width)");
    return flow;
  }

 private:
  std::vector<std::string> depth_, flow_, flowMask_;
};

}  // namespace

Sequences dynamicReplica(const std::string& root, const DatasetOptions& options, int limit) {
  const std::string name = "frame_annotations_" + options.split + ".jgz";
  fs::path split = fs::path(root) / options.split;
  if (!fs::exists(split / name) && fs::exists(fs::path(root) / name)) split = root;
  const std::string file = (split / name).string();
  requireFile(file, "Dynamic Replica annotations: ROOT/" + options.split + "/" + name);
  auto fail = [&file](const std::string& where, const std::string& what) {
    throw std::runtime_error(file + ": " + where + ": " + what);
  };
  Sequences out;
  for (auto& [seq, left, right, reordered] : parseDynamicReplicaAnnotations(io::readGzip(file), file, split.string())) {
    const std::string where = "sequence " + seq;
    if (reordered)
      std::fprintf(stderr, "bidacl: warning: %s: %s lists its frames out of frame_number order; bidacl sorts them "
                   "(the release keeps the file's order, README \"Dynamic Replica\")\n", file.c_str(), where.c_str());
    if (left.empty() || left.size() != right.size())
      fail(where, std::to_string(left.size()) + " left and " + std::to_string(right.size()) + " right frames");
    const auto n = static_cast<size_t>(cutFrames(static_cast<int>(left.size()), limit));
    std::vector<std::string> l, r, depth, flow, flowMask;
    bool hasFlow = true;
    for (size_t t = 0; t < n; ++t) {
      if (left[t].number != right[t].number)
        fail(where, "left frame " + std::to_string(left[t].number) + " pairs with right frame " + std::to_string(right[t].number));
      if (left[t].depth.empty()) fail(where, "frame " + std::to_string(left[t].number) + " of the left view has no depth");
      requireFile(left[t].image, where);
      requireFile(right[t].image, where);
      requireFile(left[t].depth, where);
      l.push_back(left[t].image);
      r.push_back(right[t].image);
      depth.push_back(left[t].depth);
      if (t + 1 < n) {
        hasFlow = hasFlow && !left[t].flow.empty();
        flow.push_back(left[t].flow);
        flowMask.push_back(left[t].flowMask);
      }
    }
    if (hasFlow && n > 1) {
      for (size_t t = 0; t + 1 < n; ++t) {
        requireFile(flow[t], where + " forward flow");
        if (!flowMask[t].empty()) requireFile(flowMask[t], where + " forward flow mask");
      }
    } else {
      flow.clear();
      flowMask.clear();
    }
    const float fx = fxPixels(left[0], file, where + " left viewpoint");
    const float baseline = static_cast<float>(right[0].translation[0]) - static_cast<float>(left[0].translation[0]);
    const double focalBaseline = fx * baseline;
    if (!(focalBaseline > 0))
      fail(where, "the cameras give f·B = " + std::to_string(focalBaseline) +
                        " (expected the right camera at +x of the left one)");
    auto s = std::make_unique<DynamicReplicaSequence>(seq, std::move(l), std::move(r), std::move(depth), std::move(flow),
                                                      std::move(flowMask), focalBaseline);
    if (s->height() != left[0].height || s->width() != left[0].width)
      throw std::runtime_error(left[0].image + ": the image is " + std::to_string(s->width()) + "x" + std::to_string(s->height()) +
                               ", its annotation says " + std::to_string(left[0].width) + "x" + std::to_string(left[0].height));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace bidacl::datasets::loaders
