// libFuzzer target of the .npy reader (build: -DBIDACL_FUZZ=ON, see README). Parsing may
// only end in an array whose bytes match its shape and dtype, or a std::runtime_error
// naming the input: any other exception, a crash or a sanitizer report is a finding.
#include <cstdint>
#include <stdexcept>

#include "video/io/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto a = bidacl::io::parseNpy(data, size, "fuzz");
    if (a.bytes.size() > size) __builtin_trap();
    a.toFloat32();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
