#pragma once
#include <memory>
#include <string>

#include "video/io/interrupt.h"

namespace bidacl::io {

// An output directory that appears only when complete: files are written into
// "<dir>.partial-<pid>" and commit() puts that directory in place of <dir>. An existing
// <dir> must be empty unless `overwrite` is given; it is then replaced as a whole, by an
// atomic exchange where the filesystem offers one (renameat2 RENAME_EXCHANGE), so a
// crash leaves the old directory or the new one, never a mix of both. Without commit()
// (an error, an exception, SIGINT or SIGTERM) the partial directory is removed and
// <dir> is untouched. Partial directories of <dir> left by processes that are gone
// (killed, crashed) are removed when the next one is made.
class OutputDir {
 public:
  explicit OutputDir(std::string dir, bool overwrite = false);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  // Where to write the file `name` now.
  std::string path(const std::string& name) const;
  const std::string& finalDir() const { return dir_; }
  void commit();

 private:
  std::string dir_, partial_;
  std::unique_ptr<InterruptCleanup> cleanup_;
  bool committed_ = false;
};

}  // namespace bidacl::io
