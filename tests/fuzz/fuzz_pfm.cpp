// libFuzzer target of the PFM reader (build: -DBIDACL_FUZZ=ON, see README). Reading may
// only end in a tensor of the header's size or a std::runtime_error naming the input:
// any other exception (std::bad_alloc from a header trusted over the file's size), a
// crash or a sanitizer report is a finding.
#include <cstdint>
#include <stdexcept>

#include "video/io/pfm.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto t = bidacl::io::parsePfm(data, size, "fuzz");
    if (static_cast<size_t>(t.count()) * 4 > size) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
