// libFuzzer target of the KITTI 16-bit disparity PNG reader (build: -DBIDACL_FUZZ=ON, see
// README): bidacl's header check and the decode through OpenCV. Reading may only end in
// a (1, H, W) map or a std::runtime_error naming the input: any other exception
// (std::bad_alloc from a header trusted over the file's size), a crash or a sanitizer
// report is a finding.
#include <cstdint>
#include <stdexcept>

#include "video/io/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    bidacl::io::decodeDisparityPng16(data, size, "fuzz");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
