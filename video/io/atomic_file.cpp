#include "video/io/atomic_file.h"

#include <cstdio>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace bidacl::io {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp-" + std::to_string(::getpid())), cleanup_(tmp_) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot create (" + std::error_code(errno, std::generic_category()).message() + ")");
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.close();
  if (!out_) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw std::runtime_error(path_ + ": write failed (disk full?)");
  }
  renameInto(tmp_, path_);
  done_ = true;
}

void renameInto(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::error_code(errno, std::generic_category()).message();
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move " + temporary + " into place (" + why + ")");
  }
}

}  // namespace bidacl::io
