#include "net/checkpoint/json.h"

#include <set>
#include <stdexcept>
#include <vector>

namespace bidacl::checkpoint {
namespace {

constexpr int kMaxDepth = 32;

// nlohmann's messages start with "[json.exception.parse_error.101] ", which says nothing
// to a user.
std::string withoutExceptionId(const std::string& what) {
  const size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2) : what;
}

}  // namespace

Json parseJson(const char* text, size_t length) {
  std::vector<std::set<std::string>> names;  // member names of each object being read
  auto strict = [&names](int depth, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxDepth)
      throw std::invalid_argument("JSON: nesting deeper than " + std::to_string(kMaxDepth));
    if (event == Event::object_start) names.emplace_back();
    if (event == Event::object_end) names.pop_back();
    if (event == Event::key && !names.back().insert(parsed.get<std::string>()).second)
      throw std::invalid_argument("JSON: member \"" + parsed.get<std::string>() + "\" given twice in one object");
    return true;
  };
  try {
    return Json::parse(text, text + length, strict);
  } catch (const Json::exception& e) {
    throw std::invalid_argument("JSON: " + withoutExceptionId(e.what()));
  }
}

std::optional<int64_t> jsonInteger(const Json& v, int64_t lo, int64_t hi) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (hi < 0 || u > static_cast<uint64_t>(hi)) return std::nullopt;
    const auto i = static_cast<int64_t>(u);
    return i >= lo ? std::optional<int64_t>(i) : std::nullopt;
  }
  if (!v.is_number_integer()) return std::nullopt;
  const auto i = v.get<int64_t>();
  return i >= lo && i <= hi ? std::optional<int64_t>(i) : std::nullopt;
}

std::string jsonQuote(const std::string& s) { return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace bidacl::checkpoint
