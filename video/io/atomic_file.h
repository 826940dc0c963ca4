#pragma once
#include <fstream>
#include <string>

#include "video/io/interrupt.h"

namespace bidacl::io {

// A file written under a temporary name and renamed into place by commit(), so a
// reader never sees half a file; without commit() (or on SIGINT/SIGTERM, io::InterruptCleanup)
// the temporary is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  const std::string& temporaryPath() const { return tmp_; }
  void commit();

 private:
  std::string path_, tmp_;
  InterruptCleanup cleanup_;
  std::ofstream out_;
  bool done_ = false;
};

// Renames `temporary` to `path` (replacing it), or throws naming both.
void renameInto(const std::string& temporary, const std::string& path);

}  // namespace bidacl::io
