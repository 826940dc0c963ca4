#include "video/io/output_dir.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "video/io/atomic_file.h"
#include "video/io/output_guard.h"

namespace bidacl::io {
namespace fs = std::filesystem;
namespace {

// "<dir>.partial-<pid>" and "<dir>.old-<pid>" of processes that no longer run.
void removeStale(const std::string& dir) {
  const fs::path d = fs::absolute(dir);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(d.parent_path(), ec)) {
    const std::string name = entry.path().filename().string(), base = d.filename().string();
    for (const std::string tag : {".partial-", ".old-"}) {
      if (name.rfind(base + tag, 0) != 0) continue;
      const std::string pid = name.substr(base.size() + tag.size());
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
      if (::kill(std::stoi(pid), 0) == 0 || errno != ESRCH) continue;
      std::fprintf(stderr, "bidacl: removing %s, left by process %s that is gone\n", entry.path().c_str(), pid.c_str());
      fs::remove_all(entry.path(), ec);
    }
  }
}

void replace(const std::string& partial, const std::string& dir) {
  if (::renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
    std::error_code ec;
    fs::remove_all(partial, ec);  // now the old directory
    return;
  }
  // No atomic exchange on this filesystem: the old directory steps aside first.
  const std::string old = dir + ".old-" + std::to_string(::getpid());
  renameInto(dir, old);
  renameInto(partial, dir);
  std::error_code ec;
  fs::remove_all(old, ec);
}

}  // namespace

OutputDir::OutputDir(std::string dir, bool overwrite) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  if (dir_.empty()) throw std::invalid_argument("the output directory is an empty path");
  requireReplaceable(dir_, overwrite);
  std::error_code ec;
  const fs::path parent = fs::absolute(dir_).parent_path();
  if (!fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw std::runtime_error(dir_ + ": cannot create its parent directory (" + ec.message() + ")");
  }
  removeStale(dir_);
  partial_ = dir_ + ".partial-" + std::to_string(::getpid());
  cleanup_ = std::make_unique<InterruptCleanup>(partial_);
  fs::remove_all(partial_, ec);
  if (!fs::create_directory(partial_, ec) || ec)
    throw std::runtime_error(dir_ + ": cannot create output directory " + partial_ + " (" + ec.message() + ")");
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

std::string OutputDir::path(const std::string& name) const { return (fs::path(partial_) / name).string(); }

void OutputDir::commit() {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) renameInto(partial_, dir_);
  else replace(partial_, dir_);
  committed_ = true;
}

}  // namespace bidacl::io
