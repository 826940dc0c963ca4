#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "cl/runtime.h"

namespace bidacl::test {

// One runtime per test process: programs build once and are reused by every case.
ocl::Runtime& runtime();

// tests/fixtures (committed) and ../shared (present on developer machines and in CI).
std::string fixturePath(const std::string& name);
// The path under ../shared, or "" (with a message saying what is skipped) when absent.
std::string sharedPath(const std::string& name);

// A fresh directory under the system's temporary directory, removed with everything in
// it when the test is done.
struct TempDir {
  std::filesystem::path path;
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// A dataset rendered by bidacl synth's writer into a fresh temporary directory: `sequences`
// sequences of `frames` height×width frames under root (dir / "data"); left, right and
// disparity are the first sequence's streams.
struct RenderedDataset {
  TempDir dir;
  std::filesystem::path root, left, right, disparity;
  RenderedDataset(int height, int width, int frames, int sequences = 1, uint64_t seed = 1);
};

// The bidacl tool built beside the tests.
std::filesystem::path bidaclPath();
// The bidacl tool built beside the tests, run with `args`; its stdout and stderr are kept
// in `dir` (stdout.txt, stderr.txt) and returned with its exit code.
struct ToolRun {
  int exitCode;
  std::string out, err;
};
ToolRun runBidacl(const std::string& args, const std::filesystem::path& dir);

// The message of the exception f throws, or "(no error)".
std::string errorOf(const std::function<void()>& f);

}  // namespace bidacl::test
