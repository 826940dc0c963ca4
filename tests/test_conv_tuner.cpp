// The GPU convolution planner: its candidates, the deterministic choice, and the tuner's
// modes and cache (with a made-up clock, so the outcome is known).
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <optional>

#include "net/ops/conv_plan.h"
#include "net/ops/conv_tuner.h"
#include "tests/support.h"

using namespace bidacl;
using ops::ConvPlan;
using P = ConvPlan::Path;

namespace {
ops::ConvShape layer(int o, int c, int k, int groups = 1) {
  ops::ConvShape s;
  s.outChannels = o;
  s.inChannels = c;
  s.groups = groups;
  s.kh = s.kw = k;
  return s;
}

// Sets an environment variable for the scope, then restores what was there.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST_CASE("a GPU is offered the direct plan and the tiles that fit it, and a deterministic default") {
  const auto all = ops::gpuCandidates(layer(48, 96, 3), 1024, 32 * 1024);
  REQUIRE(all.size() == 5);
  CHECK(all[0].path == P::Direct);
  for (size_t i = 1; i < all.size(); ++i) CHECK(all[i].path == P::Tiled);
  // A device with small work-groups or local memory gets only the tiles that fit.
  for (const ConvPlan& p : ops::gpuCandidates(layer(48, 96, 3), 128, 10 * 1024))
    if (p.path == P::Tiled) CHECK((p.tile.workGroup() <= 128 && ops::tiledLocalBytes(p.tile) <= 10 * 1024));
  CHECK(ops::gpuCandidates(layer(48, 96, 3), 128, 10 * 1024).size() == 2);
  CHECK(ops::gpuCandidates(layer(6, 2, 3, 2), 1024, 32 * 1024)[0].path == P::Generic);
  CHECK(ops::gpuCandidates(layer(384, 1, 7, 384), 1024, 32 * 1024)[0].path == P::Depthwise);

  CHECK(ops::gpuDefault(all, layer(48, 96, 3), 4096).path == P::Tiled);
  CHECK(ops::gpuDefault(all, layer(48, 96, 3), 16).path == P::Direct);  // too few pixels
  CHECK(ops::gpuDefault(all, layer(2, 96, 3), 4096).path == P::Direct);  // too few channels
  CHECK(ops::gpuDefault(all, layer(48, 3, 3), 4096).path == P::Direct);  // too short a reduction
  const auto dw = ops::gpuCandidates(layer(384, 1, 7, 384), 1024, 32 * 1024);
  CHECK(ops::gpuDefault(dw, layer(384, 1, 7, 384), 4096).path == P::Depthwise);
}

TEST_CASE("the CPU planner fuses the Winograd layers whose transformed block fits local memory") {
  const ops::CpuPaths pocl{true, true, 8, 512 * 1024};
  CHECK(ops::choosePlan("CPU", layer(48, 48, 3), pocl).fused);
  CHECK(ops::choosePlan("CPU", layer(256, 227, 3), pocl).fused);   // 36·227·64 bytes fit
  CHECK_FALSE(ops::choosePlan("CPU", layer(256, 228, 3), pocl).fused);
  ops::ConvShape frames = layer(32, 48, 3);
  frames.kt = 3;  // taps over frames run in three passes
  CHECK(ops::choosePlan("CPU", frames, pocl).path == P::Winograd);
  CHECK_FALSE(ops::choosePlan("CPU", frames, pocl).fused);
  CHECK_FALSE(ops::choosePlan("CPU", layer(48, 48, 3), {true, true, 8, 32 * 1024}).fused);
  CHECK_FALSE(ops::choosePlan("CPU", layer(48, 48, 1), pocl).fused);  // not Winograd
}

TEST_CASE("a plan survives the cache's encoding, and a line that is not a plan is refused") {
  for (const ConvPlan& p : ops::gpuCandidates(layer(48, 96, 3), 1024, 32 * 1024)) {
    const auto back = ops::parsePlan(ops::encodePlan(p));
    REQUIRE(back);
    CHECK(*back == p);
    CHECK(back->describe() == p.describe());
  }
  ConvPlan fused = ops::choosePlan("CPU", layer(48, 48, 3), {true, true, 8, 512 * 1024});
  REQUIRE(fused.path == P::Winograd);
  CHECK(fused.fused);
  CHECK(ops::parsePlan(ops::encodePlan(fused)) == fused);
  // A line written before plans had the fused field reads as unfused.
  const auto old = ops::parsePlan("4 16 6 1 1 1 48 64 64 4 4");
  REQUIRE(old);
  CHECK_FALSE(old->fused);
  CHECK(old->path == P::Winograd);
  CHECK_FALSE(ops::parsePlan("3 1 8"));
  CHECK_FALSE(ops::parsePlan("tiled m64 n64"));
  CHECK_FALSE(ops::parsePlan("9 1 1 1 1 0 0 64 64 4 4"));
}

TEST_CASE("the tuner measures once per device and shape class and keeps the winner in its cache") {
  const test::TempDir dir;
  const std::string cache = dir / "sub/conv-plans.tsv";
  const ScopedEnv path("BIDACL_CONV_CACHE", cache.c_str());
  const ocl::DeviceInfo& dev = test::runtime().device();
  const auto candidates = ops::gpuCandidates(layer(48, 96, 3), 1024, 32 * 1024);
  const ConvPlan fallback = candidates[0];
  int launches = 0;
  // Candidate 2 is the fastest on this clock.
  const auto clock = [&](const ConvPlan& p) {
    ++launches;
    return p == candidates[2] ? 1e-3 : 2e-3;
  };
  const auto never = [&](const ConvPlan&) -> double { FAIL("measured again"); return 0; };

  SUBCASE("measuring") {
    const ScopedEnv mode("BIDACL_CONV_TUNE", "measure");
    CHECK(ops::tunedPlan(dev, "class A", candidates, fallback, clock) == candidates[2]);
    CHECK(launches == 6 * static_cast<int>(candidates.size()));  // a warm-up and five rounds each
    CHECK(ops::tunedPlan(dev, "class A", candidates, fallback, never) == candidates[2]);
    const std::string text = read(cache);
    CHECK(text.find(dev.name + "\t" + dev.driver + "\tclass A\t" + ops::encodePlan(candidates[2])) !=
          std::string::npos);
    CHECK(text.find("2.0000 ms") != std::string::npos);  // the times that chose it
    // Another class is measured on its own.
    CHECK(ops::tunedPlan(dev, "class B", candidates, fallback, clock) == candidates[2]);
    CHECK(launches == 12 * static_cast<int>(candidates.size()));
  }
  SUBCASE("a cache written by another process is read, and a stale entry is measured again") {
    std::filesystem::create_directories(dir.path / "sub");
    std::ofstream(cache) << dev.name << '\t' << dev.driver << "\tclass C\t" << ops::encodePlan(candidates[3])
                         << "\tby hand\n"
                         << dev.name << '\t' << dev.driver << "\tclass D\t9 9 9\n";
    const ScopedEnv mode("BIDACL_CONV_TUNE", "measure");
    CHECK(ops::tunedPlan(dev, "class C", candidates, fallback, never) == candidates[3]);
    CHECK(ops::tunedPlan(dev, "class D", candidates, fallback, clock) == candidates[2]);
    CHECK(launches > 0);
  }
  SUBCASE("off, a forced path, and a bad setting") {
    {
      const ScopedEnv mode("BIDACL_CONV_TUNE", "off");
      CHECK(ops::tunedPlan(dev, "class E", candidates, fallback, never) == fallback);
    }
    {
      const ScopedEnv mode("BIDACL_CONV_TUNE", "tiled");
      CHECK(ops::tunedPlan(dev, "class E", candidates, fallback, never) == candidates[1]);
    }
    {
      const ScopedEnv mode("BIDACL_CONV_TUNE", "depthwise");  // not a candidate here
      CHECK(ops::tunedPlan(dev, "class E", candidates, fallback, never) == fallback);
    }
    const ScopedEnv mode("BIDACL_CONV_TUNE", "fastest");
    CHECK_THROWS_WITH_AS(ops::tunedPlan(dev, "class E", candidates, fallback, never),
                         doctest::Contains("BIDACL_CONV_TUNE"), std::invalid_argument);
    CHECK_FALSE(std::filesystem::exists(cache));
  }
  SUBCASE("unset: a CPU driver's timings choose nothing") {
    const ScopedEnv mode("BIDACL_CONV_TUNE", nullptr);
    REQUIRE((dev.device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) == 0);
    CHECK(ops::tunedPlan(dev, "class F", candidates, fallback, never) == fallback);
  }
  SUBCASE("a candidate that fails to launch is left out") {
    const ScopedEnv mode("BIDACL_CONV_TUNE", "measure");
    const auto failing = [&](const ConvPlan& p) {
      if (p == candidates[2]) throw std::runtime_error("CL_OUT_OF_RESOURCES");
      return p == candidates[4] ? 1e-3 : 2e-3;
    };
    CHECK(ops::tunedPlan(dev, "class G", candidates, fallback, failing) == candidates[4]);
  }
}
