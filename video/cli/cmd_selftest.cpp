#include <cstdio>
#include <stdexcept>
#include <iostream>

#include "net/opcheck/harness.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#if BIDACL_VIDEO
#include "video/filter/alignment_filter_cases.h"
#endif

namespace bidacl::cli {
namespace {

const std::vector<Option> kOptions = {
    {"device", true, "", "OpenCL device: 'P:D' or part of its name (default: BIDACL_DEVICE, first GPU, first CPU; Oclgrind only by name)"},
    {"op", true, "", "check only the ops whose name contains this (repeatable)", {}, {}, {}, /*repeatable=*/true},
    {"size", true, "full",
     "full, or small: fewer, smaller cases that still reach every kernel and plan (simulators); network: the "
     "networks' sizes (for --perf, its default there)"},
    {"seed", true, "1", "seed of the random inputs (each case's own inputs also depend on its name)", integer(0, 4294967295.0)},
    {"list", false, "", "list the chosen cases (op and name) without running them"},
    {"perf", false, "", "time the chosen cases instead of checking them: per launch, GFLOP/s, GB/s"},
    {"reps", true, "10", "launches timed per case with --perf (the median is reported)", integer(1, 10000), {"perf"}},
};

// The engine's op cases and, where the video layer is built, its own.
std::vector<opcheck::OpCase> everyCase() {
#if BIDACL_VIDEO
  return opcheck::allCasesWithVideo();
#else
  return opcheck::allCases();
#endif
}

void printDevice(const ocl::Runtime& rt) {
  std::printf("device: %s (%s), %s plans\n", rt.device().name.c_str(), rt.device().platform.c_str(),
              rt.device().type.c_str());
}

// Perf mode: each case's device call timed; a case that fails to run is reported and
// makes the exit status non-zero.
int timeCases(const std::vector<opcheck::OpCase>& cases, ocl::Runtime& rt, unsigned seed, int reps) {
  std::printf("%-20s %-44s %10s %9s %8s\n", "op", "case", "ms/launch", "GFLOP/s", "GB/s");
  int failed = 0;
  for (const auto& c : cases) {
    const opcheck::PerfRun run = opcheck::timeCase(c, rt, seed, reps);
    if (!run.error.empty()) {
      ++failed;
      std::printf("%-20s %-44s FAILED: %s\n", c.op.c_str(), c.name.c_str(), run.error.c_str());
    } else if (c.work.flops > 0) {
      std::printf("%-20s %-44s %10.3f %9.1f %8.1f\n", c.op.c_str(), c.name.c_str(), run.ms, run.gflops, run.gbs);
    } else {
      std::printf("%-20s %-44s %10.3f %9s %8.1f\n", c.op.c_str(), c.name.c_str(), run.ms, "-", run.gbs);
    }
    std::fflush(stdout);
  }
  return failed ? 1 : 0;
}

// Each case against its reference: a line per case, a summary, non-zero on a mismatch.
int checkCases(const std::vector<opcheck::OpCase>& cases, ocl::Runtime& rt, unsigned seed) {
  int failed = 0, passed = 0;
  double seconds = 0;
  for (const auto& c : cases) {
    const opcheck::CaseRun run = opcheck::runCase(c, rt, seed);
    const opcheck::CaseResult& r = run.result;
    (r.passed() ? passed : failed)++;
    seconds += run.seconds;
    std::printf("%-4s %-14s %-36s max rel. error %.2e (bound %.0e) %7.3f s%s%s\n", r.passed() ? "ok" : "FAIL",
                c.op.c_str(), c.name.c_str(), r.maxError, r.tolerance, run.seconds, r.passed() ? "" : "  ",
                r.passed() ? "" : r.detail.c_str());
    std::fflush(stdout);
  }
  std::printf("%d passed, %d failed (%.1f s)\n", passed, failed, seconds);
  return failed ? 1 : 0;
}

int run(const std::vector<std::string>& argv) {
  Args args("selftest", kOptions, argv);
  const bool perf = args.flag("perf"), list = args.flag("list");
  const auto size = opcheck::parseSizeClass(args.has("size") || !perf ? args.get("size") : "network");
  if (size == opcheck::SizeClass::Network && !perf && !list)
    throw std::invalid_argument("--size network: those cases are for --perf (or --list) only");
  const auto cases = opcheck::selectCases(everyCase(), args.getAll("op"), size);
  if (list) {
    for (const auto& c : cases) std::printf("%-20s %s\n", c.op.c_str(), c.name.c_str());
    std::printf("%zu cases\n", cases.size());
    return 0;
  }
  const auto seed = static_cast<unsigned>(args.getInt("seed"));
  ocl::Runtime rt(args.get("device"));
  printDevice(rt);
  return perf ? timeCases(cases, rt, seed, args.getInt("reps")) : checkCases(cases, rt, seed);
}

}  // namespace

Command selftestCommand() {
  return {"selftest", "check every OpenCL op against its CPU reference on a device",
          helpText("selftest",
                   "Runs every kernel of bidacl on the chosen device with random inputs and compares\n"
                   "the results with plain C++ reference implementations; exits non-zero on a mismatch.\n"
                   "Use it to vet a new device or driver before trusting its numbers. BIDACL_PLAN_AS=GPU\n"
                   "makes every op take the plans it takes on a GPU (to test them on a CPU driver).\n"
                   "--perf times the same cases' device calls instead (by default at the networks' sizes).",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
