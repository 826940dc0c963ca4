#include <cstdio>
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
    {"size", true, "full", "full, or small: fewer, smaller cases that still reach every kernel and plan (simulators)"},
    {"seed", true, "1", "seed of the random inputs (each case's own inputs also depend on its name)", integer(0, 4294967295.0)},
};

// The engine's op cases and, where the video layer is built, its own.
std::vector<opcheck::OpCase> everyCase() {
#if BIDACL_VIDEO
  return opcheck::allCasesWithVideo();
#else
  return opcheck::allCases();
#endif
}

int run(const std::vector<std::string>& argv) {
  Args args("selftest", kOptions, argv);
  const auto cases = opcheck::selectCases(everyCase(), args.getAll("op"), opcheck::parseSizeClass(args.get("size")));
  const auto seed = static_cast<unsigned>(args.getInt("seed"));
  ocl::Runtime rt(args.get("device"));
  std::printf("device: %s (%s), %s plans\n", rt.device().name.c_str(), rt.device().platform.c_str(),
              rt.device().type.c_str());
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

}  // namespace

Command selftestCommand() {
  return {"selftest", "check every OpenCL op against its CPU reference on a device",
          helpText("selftest",
                   "Runs every kernel of bidacl on the chosen device with random inputs and compares\n"
                   "the results with plain C++ reference implementations; exits non-zero on a mismatch.\n"
                   "Use it to vet a new device or driver before trusting its numbers. BIDACL_PLAN_AS=GPU\n"
                   "makes every op take the plans it takes on a GPU (to test them on a CPU driver).",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
