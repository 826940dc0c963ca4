#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <random>

#include "tests/support.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::test {

ocl::Runtime& runtime() {
  static ocl::Runtime rt("", 3);
  return rt;
}

std::string fixturePath(const std::string& name) { return std::string(BIDACL_FIXTURES) + "/" + name; }

std::string sharedPath(const std::string& name) {
  const std::string p = std::string(BIDACL_SHARED) + "/" + name;
  if (std::filesystem::exists(p)) return p;
  std::printf("skipping what needs %s: ../shared is not present\n", p.c_str());
  return "";
}

std::filesystem::path bidaclPath() {
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path() / "bidacl";
}

ToolRun runBidacl(const std::string& args, const std::filesystem::path& dir) {
  const auto tool = bidaclPath();
  const std::string cmd =
      tool.string() + " " + args + " > " + (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(status), slurp(dir / "stdout.txt"), slurp(dir / "stderr.txt")};
}

TempDir::TempDir() {
  path = std::filesystem::temp_directory_path() / ("bidacl-test-" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

RenderedDataset::RenderedDataset(int height, int width, int frames, int sequences, uint64_t seed) {
  synth::DatasetOptions d;
  d.out = dir / "data";
  d.sequences = sequences;
  d.seed = seed;
  d.scene.height = height;
  d.scene.width = width;
  d.scene.frames = frames;
  synth::writeDataset(d);
  root = d.out;
  left = root / "seq0000/left";
  right = root / "seq0000/right";
  disparity = root / "seq0000/disparity";
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace bidacl::test
