#include "video/io/output_guard.h"

#include <cerrno>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace bidacl::io {
namespace fs = std::filesystem;
namespace {

// Absolute, with links and "..", "." resolved as far as the path exists.
fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

// Whether `inner` is `outer` or lies inside it, compared by whole components.
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

void requireNotInputs(const std::string& option, const std::string& out, const std::vector<std::string>& inputs) {
  const fs::path o = resolved(out);
  for (const auto& input : inputs) {
    if (input.empty()) continue;
    const fs::path in = resolved(input);
    if (o == in) throw std::invalid_argument(option + " " + out + " is the input " + input + ": outputs never replace inputs");
    if (within(o, in)) throw std::invalid_argument(option + " " + out + " lies inside the input " + input);
    if (within(in, o)) throw std::invalid_argument(option + " " + out + " contains the input " + input);
  }
}

void requireCreatable(const std::string& option, const std::string& path) {
  std::error_code ec;
  fs::path ancestor = fs::absolute(path).parent_path();
  while (!fs::exists(ancestor, ec) && ancestor.has_parent_path() && ancestor != ancestor.parent_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec))
    throw std::invalid_argument(option + " " + path + ": " + ancestor.string() + " is not a directory");
  // Outputs are written under temporary names and renamed, so what matters is whether a
  // file can be created there; a probe answers that where permission bits do not (root,
  // read-only mounts, /proc).
  const fs::path probe = ancestor / (".bidacl-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);
  if (fd < 0)
    throw std::invalid_argument(option + " " + path + ": cannot write in " + ancestor.string() + " (" +
                                std::error_code(errno, std::generic_category()).message() + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void requireReplaceable(const std::string& dir, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw std::invalid_argument(dir + ": exists and is not a directory");
  if (!overwrite && !fs::is_empty(dir, ec))
    throw std::invalid_argument(dir + ": exists and is not empty; give --overwrite to replace it (its files are not merged)");
}

void checkOutputDir(const std::string& option, const std::string& dir, const std::vector<std::string>& inputs,
                    bool overwrite) {
  if (dir.empty()) throw std::invalid_argument(option + " is empty: give the output directory");
  requireNotInputs(option, dir, inputs);
  requireCreatable(option, dir);
  try {
    requireReplaceable(dir, overwrite);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + e.what());
  }
}

void checkOutputFile(const std::string& option, const std::string& file, const std::vector<std::string>& inputs) {
  if (file.empty()) throw std::invalid_argument(option + " is empty: give a file name");
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw std::invalid_argument(option + " " + file + " is a directory, not a file");
  requireNotInputs(option, file, inputs);
  requireCreatable(option, file);
}

}  // namespace bidacl::io
