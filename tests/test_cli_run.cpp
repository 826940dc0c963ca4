// `bidacl run` as a user runs it: the built binary on image directories, its outputs,
// summary and trace, and its refusals (non-zero exit, a message naming the problem,
// nothing written).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support.h"
#include "video/io/npy.h"
#include "video/io/pfm.h"

namespace fs = std::filesystem;
using namespace bidacl;

namespace {


// 4 rendered frames of 48×96.
struct Fixture : test::RenderedDataset {
  Fixture() : RenderedDataset(48, 96, 4) {}
};

}  // namespace

TEST_CASE("bidacl run writes every requested output, a summary and a trace") {
  Fixture f;
  const fs::path out = f.dir.path / "result";
  const auto r = test::runBidacl("run --left " + f.left.string() + " --right " + f.right.string() + " --out " + out.string() +
                               " --format pfm,png16,npy --focal 80 --baseline 0.1 --depth --preview --slice-rows 10 --confidence"
                               " --resize 32x64 --trace " + (f.dir.path / "trace.json").string() + " --quiet",
                           f.dir.path);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (const char* name : {"000000.pfm", "000003.png", "disparity.npy", "depth/000002.pfm", "preview.mp4", "slice_row10.png",
                           "confidence/000001.png"})
    CHECK(fs::exists(out / name));
  // Processed at 32×64, written at the input's 48×96 with disparities scaled ×1.5.
  const auto d = io::readPfm((out / "000001.pfm").string());
  CHECK(d.shape == ocl::Shape{1, 48, 96});
  CHECK(io::readNpy((out / "disparity.npy").string()).shape == std::vector<int64_t>{4, 48, 96});
  CHECK(r.out.find("\"frames\": 4") != std::string::npos);
  CHECK(r.out.find("\"filter forward\"") != std::string::npos);
  CHECK(r.out.find("\"overlap\"") != std::string::npos);
  std::ifstream trace(f.dir.path / "trace.json");
  std::stringstream t;
  t << trace.rdbuf();
  CHECK(t.str().find("\"forward 3: filter_step\"") != std::string::npos);
}

TEST_CASE("a run that does not fit its memory budget retries with smaller chunks, or says why not") {
  Fixture f;
  const fs::path out = f.dir.path / "result";
  // The filter holds about 56 bytes a pixel and frame (48×96: 0.26 MB), and the next
  // chunk's frames and flows are on the device while a chunk is filtered: the 4 frames
  // in one chunk need about 1.1 MB, chunks of 1 with a look-ahead of 1 fit 0.8 MB.
  auto r = test::runBidacl("run --left " + f.left.string() + " --right " + f.right.string() + " --out " + out.string() +
                         " --chunk 8 --lookahead 8 --max-memory 0.8 --quiet",
                     f.dir.path);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("ran out of memory; retrying with --chunk 4") != std::string::npos);
  CHECK(fs::exists(out / "000003.pfm"));
  fs::remove_all(out);
  r = test::runBidacl("run --left " + f.left.string() + " --right " + f.right.string() + " --out " + out.string() +
                    " --max-memory 0.1 --quiet",
                f.dir.path);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("memory limit") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("bidacl run refuses bad input with a message and leaves nothing behind") {
  Fixture f;
  const fs::path out = f.dir.path / "result";
  fs::create_directories(f.dir.path / "short");
  fs::copy(f.left / "000000.png", f.dir.path / "short/000000.png");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--left " + f.left.string() + " --right " + (f.dir.path / "short").string(), "holds 4 frames but"},
      {"--left " + f.left.string() + " --right " + (f.dir.path / "missing").string(), "missing: no such directory"},
      {"--left " + f.left.string() + " --right " + f.right.string() + " --method raft", "--method 'raft' is not available"},
      {"--left " + f.left.string() + " --right " + f.right.string() + " --depth", "--depth needs the camera: --focal and --baseline, or --calibration"},
      {"--left " + f.left.string() + " --right " + f.right.string() + " --method sgbm --weights x.pth",
       "sgbm is weight-free: --weights is for the network methods"},
      {"--left " + f.left.string() + " --right " + f.right.string() + " --frames 3:9", "outside the 4 frames"},
      {"--left " + f.left.string() + " --right " + f.right.string() + " --resize 0x5", "--resize: a size is HxW"},
      {"--sbs " + (f.dir.path / "none.mp4").string(), "none.mp4: no such file"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = test::runBidacl("run " + c.args + " --out " + out.string() + " --quiet", f.dir.path);
    CHECK(r.exitCode != 0);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  fs::copy(f.right / "000001.png", f.dir.path / "short/000001.png");
  fs::copy(f.right / "000002.png", f.dir.path / "short/000002.png");
  std::ofstream(f.dir.path / "short/000003.png") << "not an image";
  const auto r = test::runBidacl("run --left " + f.left.string() + " --right " + (f.dir.path / "short").string() + " --out " +
                               out.string() + " --quiet",
                           f.dir.path);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("000003.png: not a readable image") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(f.dir.path)) CHECK(e.path().filename().string().find(".partial-") == std::string::npos);
}
