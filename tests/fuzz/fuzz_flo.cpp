// libFuzzer target of the Middlebury .flo reader (build: -DBIDACL_FUZZ=ON, see README).
// Reading may only end in a flow of the header's size or a std::runtime_error naming the
// input: any other exception, a crash or a sanitizer report is a finding.
#include <cstdint>
#include <stdexcept>

#include "video/io/flo.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto t = bidacl::io::parseFlo(data, size, "fuzz");
    if (static_cast<size_t>(t.count()) * 4 + 12 != size) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
