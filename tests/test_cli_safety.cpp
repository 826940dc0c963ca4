// The tool as a careless user meets it: outputs that would land in the inputs, an
// existing output directory, interrupted runs, and options that are out of range, do
// nothing or conflict. Every refusal comes before any work: a message naming the option
// or path, a non-zero exit, and nothing written.
#include <doctest/doctest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "tests/support.h"
#include "video/io/pfm.h"

namespace fs = std::filesystem;
using namespace bidacl;

namespace {

// 4 rendered frames of 32×64.
struct Fixture : test::RenderedDataset {
  Fixture() : RenderedDataset(32, 64, 4) {}
  std::string input() const { return "--left " + left.string() + " --right " + right.string(); }
  test::ToolRun run(const std::string& args) const { return test::runBidacl("run " + args + " --quiet", dir.path); }
};

std::map<std::string, uintmax_t> listing(const fs::path& dir) {
  std::map<std::string, uintmax_t> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().string()] = e.file_size();
  return files;
}

bool nothingPartial(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".partial-") != std::string::npos) return false;
  return true;
}

// Starts the tool with `args`, its output to `log`; returns its process id.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string tool = test::bidaclPath().string();
    argv.push_back(const_cast<char*>(tool.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    FILE* out = std::fopen(log.c_str(), "w");
    dup2(fileno(out), 1);
    dup2(fileno(out), 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

bool waitFor(const std::function<bool()>& condition, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

TEST_CASE("an output that is, lies inside or contains an input is refused and the input stays as it was") {
  Fixture f;
  const auto before = listing(f.root);
  struct Case {
    fs::path out;
    std::string message;
  };
  const std::vector<Case> cases = {
      {f.left, "is the input " + f.left.string()},
      {f.left / "sub", "lies inside the input " + f.left.string()},
      {f.root, "contains the input " + f.left.string()},
      {f.left / "000000.png", "lies inside the input"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.out);
    // The reproduction: png16 disparities would replace the left frames.
    const auto r = f.run(f.input() + " --out " + c.out.string() + " --method sgbm --format png16 --overwrite");
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
  }
  CHECK(listing(f.root) == before);
  CHECK(nothingPartial(f.left.parent_path()));
}

TEST_CASE("an existing non-empty --out is refused, and with --overwrite replaced as a whole") {
  Fixture f;
  const fs::path out = f.dir.path / "result";
  REQUIRE(f.run(f.input() + " --out " + out.string() + " --method sgbm").exitCode == 0);
  CHECK(fs::exists(out / "000003.pfm"));
  auto r = f.run(f.input() + " --out " + out.string() + " --method sgbm --frames 0:2");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("--out " + out.string() + ": exists and is not empty; give --overwrite to replace it") != std::string::npos);
  CHECK(fs::exists(out / "000003.pfm"));
  // A shorter run with --overwrite: no frame of the longer one stays behind.
  r = f.run(f.input() + " --out " + out.string() + " --method sgbm --frames 0:2 --overwrite");
  CHECK(r.exitCode == 0);
  CHECK(fs::exists(out / "000001.pfm"));
  CHECK_FALSE(fs::exists(out / "000003.pfm"));
  CHECK(nothingPartial(f.dir.path));
  for (const auto& e : fs::directory_iterator(f.dir.path)) CHECK(e.path().filename().string().find(".old-") == std::string::npos);
  // An empty existing directory is simply used.
  fs::create_directories(f.dir.path / "empty");
  CHECK(f.run(f.input() + " --out " + (f.dir.path / "empty").string() + " --method sgbm").exitCode == 0);
  CHECK(fs::exists(f.dir.path / "empty/000000.pfm"));
}

TEST_CASE("SIGINT and SIGTERM stop a run, remove its partial directory and exit 130 and 143") {
  test::TempDir dir;
  for (const int signal : {SIGINT, SIGTERM}) {
    CAPTURE(signal);
    const fs::path out = dir.path / ("synth" + std::to_string(signal));
    const pid_t pid = spawn({"synth", "--out", out.string(), "--frames", "400", "--size", "64x96", "--threads", "1"},
                            dir.path / "log.txt");
    const std::string partial = out.string() + ".partial-" + std::to_string(pid);
    // Interrupted once files are being written.
    REQUIRE(waitFor([&] { return fs::exists(partial + "/seq0000/left/000001.png"); }, 300));
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 128 + signal);
    CHECK_FALSE(fs::exists(partial));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("a partial directory whose process is gone is removed by the next run into the same --out") {
  Fixture f;
  // A process id that surely runs no more: a child that has exited and been reaped.
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);
  const fs::path out = f.dir.path / "result";
  const fs::path stale = out.string() + ".partial-" + std::to_string(gone);
  fs::create_directories(stale);
  std::ofstream(stale / "000000.pfm") << "half";
  // One of a live process (this test) stays.
  const fs::path live = out.string() + ".partial-" + std::to_string(getpid());
  fs::create_directories(live);
  const auto r = f.run(f.input() + " --out " + out.string() + " --method sgbm");
  CHECK(r.exitCode == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(r.err.find("removing " + stale.string() + ", left by process " + std::to_string(gone)) != std::string::npos);
}

TEST_CASE("options are checked before any work: range, finiteness, conflicts, options that do nothing, outputs") {
  Fixture f;
  const fs::path out = f.dir.path / "result";
  fs::create_directories(f.dir.path / "adir");
  std::ofstream(f.dir.path / "cal.yaml") << "%YAML:1.0\n";
  struct Case {
    std::string args, message;
  };
  const std::string net = " --deterministic-weights --iters 2";
  const std::vector<Case> cases = {
      {"--preview --preview-fps 0", "--preview-fps: got '0', expected a finite number > 0 and <= 1000"},
      {"--preview-fps 5", "--preview-fps requires --preview"},
      {"--trace /proc/t.json", "--trace /proc/t.json: cannot write in /proc"},
      {"--summary " + (f.dir.path / "adir").string(), "--summary " + (f.dir.path / "adir").string() + " is a directory"},
      {"--depth --focal -700 --baseline 0.1", "--focal: got '-700', expected a finite number > 0"},
      {"--depth --focal 0 --baseline 0.1", "--focal: got '0', expected a finite number > 0"},
      {"--depth --focal nan --baseline 0.1", "--focal: got 'nan', expected a finite number > 0"},
      {"--depth --focal inf --baseline 0.1", "--focal: got 'inf', expected a finite number > 0"},
      {"--depth --focal 80", "--focal requires --baseline"},
      {"--focal 80 --baseline 0.1", "give the camera of --depth and --ply; without one of them they do nothing"},
      {"--depth --calibration " + (f.dir.path / "cal.yaml").string() + " --focal 80 --baseline 0.1", "--focal excludes --calibration"},
      {"--depth", "--depth needs the camera: --focal and --baseline, or --calibration"},
      {"--ply --focal 80 --baseline 0.1 --ply-edge -1", "--ply-edge: got '-1', expected a finite number > 0"},
      {"--format ''", "--format: the value is empty"},
      {"--format ,", "--format ',' names no format"},
      {"--max-memory 0", "--max-memory: got '0', expected a finite number > 0"},
      {"--max-memory -5", "--max-memory: got '-5', expected a finite number > 0"},
      {"--device ''", "--device: the value is empty"},
      {"--method sgbm --causal", "--causal is for sgbm+filter"},
      {"--method sgbm --chunk 4", "--chunk is for sgbm+filter"},
      {"--left " + f.left.string(), "--left is given 2 times"},
      {"--frames 3:1", "--frames 3:1: A must be below B"},
      {"--chunk 0", "--chunk: got '0', expected an integer in [1, 100000]"},
      {"--method raftstereo --window 99999999999" + net, "--window: got '99999999999', expected an integer in [0, 100000]"},
      {"--method bidastereo --deterministic-weights --iters 1", "--iters 1: bidastereo needs at least 2 iterations"},
      {"--method sgbm+stabilizer --deterministic-weights --iters 3", "--iters does nothing for sgbm+stabilizer"},
      {"--method raftstereo --weights x.pth --deterministic-weights", "--weights excludes --deterministic-weights"},
      {"--range 0:inf --preview", "--range expects LO:HI, finite numbers with LO < HI"},
      {"--range 0:10", "--range sets the colours of --preview and --slice-rows"},
      {"--slice-rows -3", "--slice-rows expects row numbers (0 or more), got '-3'"},
      {"--nonsense 3", "run: unknown option --nonsense (see 'bidacl run --help')"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = f.run(f.input() + " --out " + out.string() + " " + c.args);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(nothingPartial(f.dir.path));
  const auto r = f.run(f.input() + " --out ''");
  CHECK(r.err.find("--out: the value is empty") != std::string::npos);
}

TEST_CASE("a run over its --max-memory budget says so first") {
  Fixture f;
  const auto r = f.run(f.input() + " --out " + (f.dir.path / "result").string() + " --max-memory 0.001");
  CHECK(r.exitCode == 1);
  // The error's first line says what the limit was; the device's own words follow.
  CHECK(r.err.find("bidacl run: error: the run does not fit the --max-memory budget of 0.001 MB; the device reported: ") !=
        std::string::npos);
}

TEST_CASE("PFM files are not taken for frames") {
  Fixture f;
  fs::create_directories(f.dir.path / "pfm");
  io::writePfm(f.dir / "pfm/000000.pfm", ref::HostTensor({1, 4, 4}));
  const auto r = f.run("--left " + (f.dir.path / "pfm").string() + " --right " + f.right.string() + " --out " +
                       (f.dir.path / "result").string());
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("pfm: holds no frames (.png .jpg .jpeg .bmp .tif .tiff .ppm)") != std::string::npos);
}

TEST_CASE("other commands check their options and outputs before any work too") {
  Fixture f;
  const std::string out = f.dir / "out";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"stabilize --left " + f.left.string() + " --disparity " + f.left.string() + " --out " + f.left.string() +
           " --deterministic-weights", "--out " + f.left.string() + " is the input"},
      {"stabilize --left " + f.left.string() + " --disparity " + f.left.string() + " --out " + out + " --window 2",
       "--window: got '2', expected an integer in [3, 100000]"},
      {"flow --left " + f.left.string() + " --out " + (f.left / "flows").string() + " --deterministic-weights",
       "lies inside the input"},
      {"flow --left " + f.left.string() + " --out " + out + " --iters 0", "--iters: got '0', expected an integer in [1, 1000]"},
      {"synth --out " + out + " --frames 1", "--frames: got '1', expected an integer in [2, 100000]"},
      {"synth --out " + out + " --noise nan", "--noise: got 'nan', expected a finite number in [0, 100]"},
      {"synth --out " + f.root.string(), "--out " + f.root.string() + ": exists and is not empty"},
      {"eval --dataset synthetic --root " + f.root.string() + " --method sgbm --json " + f.root.string(),
       "--json " + f.root.string() + " is a directory, not a file"},
      {"eval --dataset synthetic --root " + f.root.string() + " --method sgbm --save-predictions " +
           (f.root / "seq0000").string(), "--save-predictions " + (f.root / "seq0000").string() + " lies inside the input"},
      {"eval --dataset synthetic --root " + f.root.string() + " --method sgbm --frames-limit -1",
       "--frames-limit: got '-1', expected an integer in [0, 1e+09]"},
      {"demo --out " + out + " --size 8x8", "--size 8x8: the demo needs frames of at least"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = test::runBidacl(c.args + (c.args.rfind("synth", 0) == 0 ? "" : " --quiet"), f.dir.path);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("eval on frames too small for the metrics' DIS flow names the dataset and the option, before any work") {
  // A dataset whose second sequence is 8×16: the first one is not evaluated either.
  Fixture f;
  const test::RenderedDataset small(8, 16, 3);
  fs::copy(small.root / "seq0000", f.root / "seq0001", fs::copy_options::recursive);
  const std::string predictions = f.dir / "predictions";
  const auto r = test::runBidacl("eval --dataset synthetic --root " + f.root.string() + " --method sgbm --save-predictions " +
                                     predictions + " --quiet",
                                 f.dir.path);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("synthetic sequence seq0001 has 16x8 frames, smaller than the 12x12 the metrics' DIS flow needs "
                   "(TCM, and OPW/RTC with --metric-flow dis): use --metric-flow raft") != std::string::npos);
  CHECK_FALSE(fs::exists(predictions));
  CHECK(nothingPartial(f.dir.path));
}
