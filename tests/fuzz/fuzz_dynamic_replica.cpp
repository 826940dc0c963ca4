// libFuzzer target of the Dynamic Replica annotation parser (build: -DBIDACL_FUZZ=ON, see
// README). An input starting with gzip's magic is inflated first, as a .jgz is; anything
// else is parsed as the JSON text, past the CRC that would reject most mutations. Parsing
// may only end in sequences or a std::runtime_error naming the input: any other
// exception, a crash or a sanitizer report (an out-of-range number cast to int) is a
// finding.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "video/datasets/dynamic_replica_annotations.h"
#include "video/io/gzip.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    const std::string text = gzip ? bidacl::io::inflateGzip(data, size, "fuzz")
                                   : std::string(reinterpret_cast<const char*>(data), size);
    for (const auto& s : bidacl::datasets::parseDynamicReplicaAnnotations(text, "fuzz", "split"))
      for (const auto& f : s.left)
        if (f.height < 1 || f.width < 1) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
