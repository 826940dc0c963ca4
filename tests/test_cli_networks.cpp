// The network commands as a user runs them, with the deterministic weights on a tiny
// rendered video: their outputs, naming and refusals (non-zero exit, a message naming
// the problem, nothing written).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support.h"
#include "video/io/flo.h"
#include "video/io/pfm.h"

namespace fs = std::filesystem;
using namespace bidacl;

namespace {

// 4 rendered frames of 64×128 with their ground-truth disparities.
struct Video : test::RenderedDataset {
  Video() : RenderedDataset(64, 128, 4) {}
};

}  // namespace

TEST_CASE("bidacl stabilize writes positive disparities named after its inputs, or refuses") {
  Video v;
  const std::string out = v.dir / "stabilized";
  auto r = test::runBidacl("stabilize --left " + v.left.string() + " --disparity " + v.disparity.string() + " --out " + out +
                      " --deterministic-weights --window 3 --quiet --summary " + (v.dir / "summary.json"),
                  v.dir.path);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (int i = 0; i < 4; ++i) {
    const auto d = io::readPfm(out + "/00000" + std::to_string(i) + ".pfm");
    CHECK(d.shape == ocl::Shape{1, 64, 128});
  }
  fs::remove_all(out);
  r = test::runBidacl("stabilize --left " + v.left.string() + " --disparity " + v.disparity.string() + " --out " + out + " --weights " + v.left.string() +
                 "/000000.png --quiet",
             v.dir.path);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("000000.png") != std::string::npos);
  fs::remove(v.disparity.string() + "/000003.pfm");
  r = test::runBidacl("stabilize --left " + v.left.string() + " --disparity " + v.disparity.string() + " --out " + out + " --deterministic-weights --quiet",
             v.dir.path);
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("holds 4 frames but " + v.disparity.string() + " holds 3 disparity maps") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("bidacl flow writes both directions per pair, named after the frame each flow starts from") {
  Video v;
  const std::string out = v.dir / "flow";
  const auto r = test::runBidacl("flow --method raft --iters 2 --left " + v.left.string() + " --out " + out + " --deterministic-weights --quiet", v.dir.path);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (int i = 0; i < 3; ++i) CHECK(io::readFlo(out + "/forward/00000" + std::to_string(i) + ".flo").shape == ocl::Shape{2, 64, 128});
  for (int i = 1; i < 4; ++i) CHECK(fs::exists(out + "/backward/00000" + std::to_string(i) + ".flo"));
  CHECK_FALSE(fs::exists(out + "/forward/000003.flo"));
  CHECK_FALSE(fs::exists(out + "/backward/000000.flo"));
  CHECK(r.out.find("\"raft\"") != std::string::npos);
}

TEST_CASE("bidacl run with a network method: outputs, and the refusals of bad input") {
  Video v;
  const std::string out = v.dir / "result";
  auto r = test::runBidacl("run --method raftstereo --iters 2 --left " + v.left.string() + " --right " + v.right.string() + " --out " + out +
                      " --deterministic-weights --quiet --trace " + (v.dir / "trace.json"),
                  v.dir.path);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(io::readPfm(out + "/000003.pfm").shape == ocl::Shape{1, 64, 128});
  CHECK(r.out.find("\"raftstereo\": {\"count\": 4") != std::string::npos);
  CHECK(fs::exists(v.dir / "trace.json"));
  fs::remove_all(out);
  struct Case {
    std::string args, message;
  };
  const std::string input = "--method raftstereo --left " + v.left.string() + " --right " + v.right.string();
  const std::vector<Case> cases = {
      {input + " --weights " + (v.dir / "none.pth"), "none.pth"},
      {input + " --weights " + v.left.string() + "/000000.png", "000000.png"},
      {input, "needs its checkpoint: give --weights FILE"},
      {input + " --deterministic-weights --weights x.pth", "--weights excludes --deterministic-weights"},
      {input + " --deterministic-weights --iters 0", "--iters: got '0', expected an integer in [1, 1000]"},
      {input + " --deterministic-weights --chunk 4", "--chunk is for sgbm+filter"},
      {input + " --deterministic-weights --confidence", "--confidence is available for sgbm and sgbm+filter only"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    r = test::runBidacl("run " + c.args + " --out " + out + " --quiet", v.dir.path);
    CHECK(r.exitCode != 0);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}
