#include "video/datasets/dynamic_replica_annotations.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "net/checkpoint/json.h"

namespace bidacl::datasets {
namespace {
using checkpoint::Json;

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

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
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where, "expected a finite number");
    return x;
  }
  // An integer in [low, high] written as one, so that the conversion to int is defined.
  int integer(const Json& v, int low, int high, const std::string& where) const {
    const auto n = checkpoint::jsonInteger(v, low, high);
    if (!n) fail(where, "expected an integer from " + std::to_string(low) + " to " + std::to_string(high));
    return static_cast<int>(*n);
  }
  std::vector<double> numbers(const Json& v, const char* name, size_t count, const std::string& where) const {
    const Json& m = member(v, name, where);
    if (!m.is_array() || m.size() != count)
      fail(where, std::string("\"") + name + "\" must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& x : m) out.push_back(number(x, where + "." + name));
    return out;
  }
  // An optional path annotation: absent/null, a string, or an object with "path".
  std::string optionalPath(const Json& v, const char* name, const std::string& where) const {
    if (!v.contains(name) || v.at(name).is_null()) return "";
    const Json& m = v.at(name);
    if (m.is_string()) return m.get<std::string>();
    return string(m, "path", where + "." + name);
  }

 private:
  const std::string& file_;
};

DynamicReplicaFrame readFrame(const Reader& a, const Json& f, const std::filesystem::path& split,
                              const std::string& where) {
  constexpr int kMaxSide = 1 << 16;
  DynamicReplicaFrame fa;
  fa.number = a.integer(a.member(f, "frame_number", where), 0, std::numeric_limits<int>::max(), where + ".frame_number");
  const Json& image = a.member(f, "image", where);
  fa.image = (split / a.string(image, "path", where + ".image")).string();
  const Json& size = a.member(image, "size", where + ".image");
  if (!size.is_array() || size.size() != 2) a.fail(where + ".image", "\"size\" must be [H, W]");
  fa.height = a.integer(size[0], 1, kMaxSide, where + ".image.size");
  fa.width = a.integer(size[1], 1, kMaxSide, where + ".image.size");
  auto resolved = [&](const char* name) {
    const std::string p = a.optionalPath(f, name, where);
    return p.empty() ? p : (split / p).string();
  };
  fa.depth = resolved("depth");
  fa.flow = resolved("flow_forward");
  fa.flowMask = resolved("flow_forward_mask");
  const Json& viewpoint = a.member(f, "viewpoint", where);
  const std::string vp = where + ".viewpoint";
  fa.focal = a.numbers(viewpoint, "focal_length", 2, vp)[0];
  if (viewpoint.contains("intrinsics_format") && viewpoint.at("intrinsics_format").is_string())
    fa.intrinsicsFormat = viewpoint.at("intrinsics_format").get<std::string>();
  const auto t = a.numbers(viewpoint, "T", 3, vp);
  std::copy(t.begin(), t.end(), fa.translation);
  return fa;
}

}  // namespace

std::vector<DynamicReplicaAnnotations> parseDynamicReplicaAnnotations(const std::string& json, const std::string& file,
                                                                      const std::string& splitDir) {
  Json doc;
  try {
    doc = checkpoint::parseJson(json.data(), json.size());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  const Reader a(file);
  if (!doc.is_array()) a.fail("top level", "expected a list of frame annotations");
  std::vector<DynamicReplicaAnnotations> out;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < doc.size(); ++i) {
    const Json& f = doc.at(i);
    const std::string where = "annotation " + std::to_string(i);
    const std::string seq = a.string(f, "sequence_name", where);
    const std::string view = a.string(f, "camera_name", where);
    if (view != "left" && view != "right") a.fail(where, "camera_name is '" + view + "', expected left or right");
    if (!index.count(seq)) {
      index[seq] = out.size();
      out.push_back({seq, {}, {}, false});
    }
    auto& s = out[index[seq]];
    (view == "left" ? s.left : s.right).push_back(readFrame(a, f, splitDir, where));
  }
  auto byNumber = [](const DynamicReplicaFrame& x, const DynamicReplicaFrame& y) { return x.number < y.number; };
  for (auto& s : out)
    for (auto* frames : {&s.left, &s.right}) {
      s.reordered = s.reordered || !std::is_sorted(frames->begin(), frames->end(), byNumber);
      std::stable_sort(frames->begin(), frames->end(), byNumber);
    }
  return out;
}

}  // namespace bidacl::datasets
