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
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "net/checkpoint/json.h"
#include "video/datasets/decode.h"
#include "video/datasets/loaders.h"
#include "video/io/gzip.h"

namespace bidacl::datasets::loaders {
namespace fs = std::filesystem;
using checkpoint::Json;

namespace {

struct FrameAnnotation {
  int number = 0;
  std::string image, depth, flow, flowMask;
  int height = 0, width = 0;
  const Json* viewpoint = nullptr;
};

class Annotations {
 public:
  explicit Annotations(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + where + ": " + what);
  }
  const Json& member(const Json& v, const char* name, const std::string& where) const {
    if (!v.is_object() || !v.contains(name)) fail(where, std::string("missing \"") + name + "\"");
    return v.at(name);
  }
  std::string string(const Json& v, const char* name, const std::string& where) const {
    const Json& m = member(v, name, where);
    if (!m.is_string()) fail(where, std::string("\"") + name + "\" is not a string");
    return m.get<std::string>();
  }
  double number(const Json& v, const std::string& where) const {
    if (!v.is_number()) fail(where, "expected a number");
    return v.get<double>();
  }
  // A frame number or an image size: an integer 0 … 2^31 − 1 (written as an integer).
  int count(const Json& v, const std::string& where) const {
    const auto n = checkpoint::jsonInteger(v, 0, std::numeric_limits<int>::max());
    if (!n) fail(where, "expected an integer from 0 to " + std::to_string(std::numeric_limits<int>::max()));
    return static_cast<int>(*n);
  }
  const Json& list(const Json& v, const char* name, size_t count, const std::string& where) const {
    const Json& m = member(v, name, where);
    if (!m.is_array() || m.size() != count)
      fail(where, std::string("\"") + name + "\" must be a list of " + std::to_string(count) + " numbers");
    return m;
  }
  std::vector<double> numbers(const Json& v, const char* name, size_t count, const std::string& where) const {
    std::vector<double> out;
    for (const auto& x : list(v, name, count, where)) out.push_back(number(x, where + "." + name));
    return out;
  }
  // An optional path annotation: absent/null, a string, or an object with "path".
  std::string optionalPath(const Json& v, const char* name, const std::string& where) const {
    if (!v.contains(name) || v.at(name).is_null()) return "";
    const Json& m = v.at(name);
    if (m.is_string()) return m.get<std::string>();
    return string(m, "path", where + "." + name);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// In float32, as PyTorch computes it.
float fxPixels(const Annotations& a, const Json& viewpoint, int height, int width, const std::string& where) {
  const auto focal = static_cast<float>(a.numbers(viewpoint, "focal_length", 2, where)[0]);
  const Json* format = viewpoint.contains("intrinsics_format") ? &viewpoint.at("intrinsics_format") : nullptr;
  const std::string f = format && format->is_string() ? format->get<std::string>() : "ndc_norm_image_bounds";
  if (f == "ndc_norm_image_bounds") return focal * (static_cast<float>(width) / 2.f);
  if (f == "ndc_isotropic") return focal * (static_cast<float>(std::min(width, height)) / 2.f);
  a.fail(where, "unknown intrinsics_format '" + f + "'");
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
  const Annotations a((split / name).string());
  requireFile(a.file(), "Dynamic Replica annotations: ROOT/" + options.split + "/" + name);
  const std::string text = io::readGzip(a.file());
  Json doc;
  try {
    doc = checkpoint::parseJson(text.data(), text.size());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(a.file() + ": " + e.what());
  }
  if (!doc.is_array()) a.fail("top level", "expected a list of frame annotations");

  // sequence → view → frames, sequences in order of first appearance (the release's).
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, std::vector<FrameAnnotation>>> frames;
  for (size_t i = 0; i < doc.size(); ++i) {
    const Json& f = doc.at(i);
    const std::string where = "annotation " + std::to_string(i);
    const std::string seq = a.string(f, "sequence_name", where);
    const std::string view = a.string(f, "camera_name", where);
    if (view != "left" && view != "right") a.fail(where, "camera_name is '" + view + "', expected left or right");
    FrameAnnotation fa;
    fa.number = a.count(a.member(f, "frame_number", where), where + ".frame_number");
    const Json& image = a.member(f, "image", where);
    fa.image = (split / a.string(image, "path", where + ".image")).string();
    const Json& size = a.list(image, "size", 2, where + ".image");
    fa.height = a.count(size[0], where + ".image.size");
    fa.width = a.count(size[1], where + ".image.size");
    const std::string depth = a.optionalPath(f, "depth", where);
    if (!depth.empty()) fa.depth = (split / depth).string();
    const std::string flow = a.optionalPath(f, "flow_forward", where);
    if (!flow.empty()) fa.flow = (split / flow).string();
    const std::string mask = a.optionalPath(f, "flow_forward_mask", where);
    if (!mask.empty()) fa.flowMask = (split / mask).string();
    fa.viewpoint = &a.member(f, "viewpoint", where);
    if (!frames.count(seq)) order.push_back(seq);
    frames[seq][view].push_back(fa);
  }

  Sequences out;
  for (const auto& seq : order) {
    auto& left = frames[seq]["left"];
    auto& right = frames[seq]["right"];
    const std::string where = "sequence " + seq;
    if (left.empty() || left.size() != right.size())
      a.fail(where, std::to_string(left.size()) + " left and " + std::to_string(right.size()) + " right frames");
    auto byNumber = [](const FrameAnnotation& x, const FrameAnnotation& y) { return x.number < y.number; };
    std::stable_sort(left.begin(), left.end(), byNumber);
    std::stable_sort(right.begin(), right.end(), byNumber);
    const auto n = static_cast<size_t>(cutFrames(static_cast<int>(left.size()), limit));
    std::vector<std::string> l, r, depth, flow, flowMask;
    bool hasFlow = true;
    for (size_t t = 0; t < n; ++t) {
      if (left[t].number != right[t].number)
        a.fail(where, "left frame " + std::to_string(left[t].number) + " pairs with right frame " + std::to_string(right[t].number));
      if (left[t].depth.empty()) a.fail(where, "frame " + std::to_string(left[t].number) + " of the left view has no depth");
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
    const float fx = fxPixels(a, *left[0].viewpoint, left[0].height, left[0].width, where + " left viewpoint");
    const auto tLeft = a.numbers(*left[0].viewpoint, "T", 3, where + " left viewpoint");
    const auto tRight = a.numbers(*right[0].viewpoint, "T", 3, where + " right viewpoint");
    const float baseline = static_cast<float>(tRight[0]) - static_cast<float>(tLeft[0]);
    const double focalBaseline = fx * baseline;
    if (!(focalBaseline > 0))
      a.fail(where, "the cameras give f·B = " + std::to_string(focalBaseline) +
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
