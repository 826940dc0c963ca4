#include "net/ops/conv_tuner.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace bidacl::ops {
namespace {
constexpr int kRounds = 5;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// Cache lines are tab-separated, so a tab or newline in a name would split it.
std::string field(std::string s) {
  std::replace_if(s.begin(), s.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; }, ' ');
  return s;
}

// Per cache file: "device\tdriver\tclass" -> the encoded plan.
using Plans = std::map<std::string, std::string>;
struct Memo {
  std::mutex mutex;
  std::map<std::string, Plans> files;
};

Memo& memo() {
  static Memo m;
  return m;
}

Plans load(const std::string& path) {
  Plans plans;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string part; std::getline(ls, part, '\t');) f.push_back(part);
    if (f.size() >= 4) plans[f[0] + '\t' + f[1] + '\t' + f[2]] = f[3];  // later lines win
  }
  return plans;
}

void store(const std::string& path, const std::string& key, const ConvPlan& p, const std::string& times) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  std::ofstream out(path, std::ios::app);
  out << key << '\t' << encodePlan(p) << '\t' << times << '\n';
  if (!out) std::fprintf(stderr, "bidacl: cannot write the convolution tuning cache %s\n", path.c_str());
}

const ConvPlan* find(const std::vector<ConvPlan>& candidates, const std::optional<ConvPlan>& p) {
  if (!p) return nullptr;
  const auto it = std::find(candidates.begin(), candidates.end(), *p);
  return it == candidates.end() ? nullptr : &*it;
}

// A GPU in hardware, not a simulator (Oclgrind interprets every work-item) nor a CPU
// driver whose ops plan as for a GPU: only there do the timings choose well.
bool timesMeanSomething(const ocl::DeviceInfo& d) {
  std::string names = d.name + " " + d.platform;
  std::transform(names.begin(), names.end(), names.begin(), [](unsigned char c) { return std::tolower(c); });
  return (d.device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) && names.find("oclgrind") == std::string::npos;
}

// Times every candidate in interleaved rounds (so a load that comes and goes hits all
// alike) after one warm-up launch each (which builds its program); the median wins.
ConvPlan measure(const std::vector<ConvPlan>& candidates, const std::function<double(const ConvPlan&)>& seconds,
                 std::string& report) {
  std::vector<const ConvPlan*> live;
  std::exception_ptr first;
  for (const ConvPlan& p : candidates) {
    try {
      seconds(p);
      live.push_back(&p);
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (live.empty()) std::rethrow_exception(first);
  std::vector<std::vector<double>> t(live.size());
  for (int r = 0; r < kRounds; ++r)
    for (size_t i = 0; i < live.size(); ++i) t[i].push_back(seconds(*live[i]));
  size_t best = 0;
  std::vector<double> median(live.size());
  for (size_t i = 0; i < live.size(); ++i) {
    std::nth_element(t[i].begin(), t[i].begin() + kRounds / 2, t[i].end());
    median[i] = t[i][kRounds / 2];
    if (median[i] < median[best]) best = i;
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.4f", median[i] * 1e3);
    report += (i ? "; " : "") + live[i]->describe() + " " + ms + " ms";
  }
  return *live[best];
}
}  // namespace

TuneMode tuneMode() {
  const std::string v = env("BIDACL_CONV_TUNE");
  TuneMode m;
  if (v.empty()) return m;
  if (v == "measure") {
    m.kind = TuneMode::Kind::Measure;
    return m;
  }
  if (v == "off") {
    m.kind = TuneMode::Kind::Off;
    return m;
  }
  for (auto p : {ConvPlan::Path::Direct, ConvPlan::Path::Depthwise, ConvPlan::Path::Generic, ConvPlan::Path::Tiled,
                 ConvPlan::Path::Winograd, ConvPlan::Path::Gemm})
    if (v == pathName(p)) {
      m.kind = TuneMode::Kind::Path;
      m.path = p;
      return m;
    }
  throw std::invalid_argument("BIDACL_CONV_TUNE='" + v +
                              "': expected measure, off, direct, depthwise, generic, tiled, winograd or gemm");
}

std::string tuneCachePath() {
  if (const std::string p = env("BIDACL_CONV_CACHE"); !p.empty()) return p;
  const std::string xdg = env("XDG_CACHE_HOME"), home = env("HOME");
  const std::string dir = !xdg.empty() ? xdg : (home.empty() ? "." : home) + "/.cache";
  return dir + "/bidacl/conv-plans.tsv";
}

ConvPlan tunedPlan(const ocl::DeviceInfo& device, const std::string& shapeClass,
                   const std::vector<ConvPlan>& candidates, const ConvPlan& fallback,
                   const std::function<double(const ConvPlan&)>& seconds) {
  const TuneMode mode = tuneMode();
  if (mode.kind == TuneMode::Kind::Off || (mode.kind == TuneMode::Kind::Auto && !timesMeanSomething(device)))
    return fallback;
  if (mode.kind == TuneMode::Kind::Path) {
    for (const ConvPlan& p : candidates)
      if (p.path == mode.path) return p;
    return fallback;
  }
  const std::string key = field(device.name) + '\t' + field(device.driver) + '\t' + field(shapeClass);
  const std::string path = tuneCachePath();
  Memo& m = memo();
  std::lock_guard<std::mutex> lock(m.mutex);  // one measurement at a time, each once
  auto file = m.files.find(path);
  if (file == m.files.end()) file = m.files.emplace(path, load(path)).first;
  Plans& plans = file->second;
  if (const auto it = plans.find(key); it != plans.end())
    if (const ConvPlan* p = find(candidates, parsePlan(it->second))) return *p;
  std::string report;
  const ConvPlan best = measure(candidates, seconds, report);
  plans[key] = encodePlan(best);
  store(path, key, best, report);
  return best;
}

}  // namespace bidacl::ops
