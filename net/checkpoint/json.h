#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace bidacl::checkpoint {

// JSON documents as nlohmann's ordered_json: objects keep their members in file order (a
// safetensors header's tensors, a report's metrics).
using Json = nlohmann::ordered_json;

// nlohmann's parser (RFC 8259, UTF-8 checked) made as strict as our readers need: a
// member name given twice in one object is refused (a checkpoint must not carry two
// tensors under one key, nor a report two values for one field), and so is nesting
// deeper than 32. Throws std::invalid_argument saying what and where.
Json parseJson(const char* text, size_t length);

// v as an integer in [lo, hi]; nothing when it is another kind of value, a number written
// with a fraction or exponent, or an integer out of range (nlohmann keeps integers up to
// 2^64 − 1 exact and turns larger ones into doubles, which this refuses too).
std::optional<int64_t> jsonInteger(const Json& v, int64_t lo = std::numeric_limits<int64_t>::min(),
                                   int64_t hi = std::numeric_limits<int64_t>::max());

// s as a JSON string; bytes that are not UTF-8 become U+FFFD (names from file systems).
std::string jsonQuote(const std::string& s);

}  // namespace bidacl::checkpoint
