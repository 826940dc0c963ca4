#include "video/datasets/dynamic_replica_annotations.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "net/checkpoint/json.h"

namespace bidacl::datasets {
namespace {
using checkpoint::JsonValue;

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + where + ": " + what);
  }
  const JsonValue& member(const JsonValue& v, const char* name, const std::string& where) const {
    const JsonValue* m = v.kind == JsonValue::Kind::Object ? v.member(name) : nullptr;
    if (!m) fail(where, std::string("missing \"") + name + "\"");
    return *m;
  }
  std::string string(const JsonValue& v, const char* name, const std::string& where) const {
    const JsonValue& m = member(v, name, where);
    if (m.kind != JsonValue::Kind::String) fail(where, std::string("\"") + name + "\" is not a string");
    return m.string;
  }
  double number(const JsonValue& v, const std::string& where) const {
    double x = 0;
    if (v.kind == JsonValue::Kind::Integer) x = static_cast<double>(v.integer);
    else if (v.kind == JsonValue::Kind::Real) x = v.real;
    else fail(where, "expected a number");
    if (!std::isfinite(x)) fail(where, "expected a finite number");
    return x;
  }
  // A whole number in [low, high], so that the conversion to int is defined.
  int integer(const JsonValue& v, double low, double high, const std::string& where) const {
    const double x = number(v, where);
    if (x != std::floor(x) || x < low || x > high)
      fail(where, "expected a whole number in [" + std::to_string(static_cast<long>(low)) + ", " +
                      std::to_string(static_cast<long>(high)) + "], got " + std::to_string(x));
    return static_cast<int>(x);
  }
  std::vector<double> numbers(const JsonValue& v, const char* name, size_t count, const std::string& where) const {
    const JsonValue& m = member(v, name, where);
    if (m.kind != JsonValue::Kind::Array || m.array.size() != count)
      fail(where, std::string("\"") + name + "\" must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& x : m.array) out.push_back(number(x, where + "." + name));
    return out;
  }
  // An optional path annotation: absent/null, a string, or an object with "path".
  std::string optionalPath(const JsonValue& v, const char* name, const std::string& where) const {
    const JsonValue* m = v.member(name);
    if (!m || m->kind == JsonValue::Kind::Null) return "";
    if (m->kind == JsonValue::Kind::String) return m->string;
    return string(*m, "path", where + "." + name);
  }

 private:
  const std::string& file_;
};

DynamicReplicaFrame readFrame(const Reader& a, const JsonValue& f, const std::filesystem::path& split,
                              const std::string& where) {
  constexpr double kMaxSide = 1 << 16;
  DynamicReplicaFrame fa;
  fa.number = a.integer(a.member(f, "frame_number", where), 0, 1e9, where + ".frame_number");
  const JsonValue& image = a.member(f, "image", where);
  fa.image = (split / a.string(image, "path", where + ".image")).string();
  const JsonValue& size = a.member(image, "size", where + ".image");
  if (size.kind != JsonValue::Kind::Array || size.array.size() != 2) a.fail(where + ".image", "\"size\" must be [H, W]");
  fa.height = a.integer(size.array[0], 1, kMaxSide, where + ".image.size");
  fa.width = a.integer(size.array[1], 1, kMaxSide, where + ".image.size");
  auto resolved = [&](const char* name) {
    const std::string p = a.optionalPath(f, name, where);
    return p.empty() ? p : (split / p).string();
  };
  fa.depth = resolved("depth");
  fa.flow = resolved("flow_forward");
  fa.flowMask = resolved("flow_forward_mask");
  const JsonValue& viewpoint = a.member(f, "viewpoint", where);
  const std::string vp = where + ".viewpoint";
  fa.focal = a.numbers(viewpoint, "focal_length", 2, vp)[0];
  if (const JsonValue* format = viewpoint.member("intrinsics_format"))
    if (format->kind == JsonValue::Kind::String) fa.intrinsicsFormat = format->string;
  const auto t = a.numbers(viewpoint, "T", 3, vp);
  std::copy(t.begin(), t.end(), fa.translation);
  return fa;
}

}  // namespace

std::vector<DynamicReplicaAnnotations> parseDynamicReplicaAnnotations(const std::string& json, const std::string& file,
                                                                      const std::string& splitDir) {
  JsonValue doc;
  try {
    doc = checkpoint::parseJson(json.data(), json.size());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  const Reader a(file);
  if (doc.kind != JsonValue::Kind::Array) a.fail("top level", "expected a list of frame annotations");
  std::vector<DynamicReplicaAnnotations> out;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < doc.array.size(); ++i) {
    const JsonValue& f = doc.array[i];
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
