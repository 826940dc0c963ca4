#include "video/eval/report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "net/checkpoint/json.h"
#include "video/metrics/report.h"

namespace bidacl::eval {
namespace {

using checkpoint::Json;
using checkpoint::jsonQuote;

constexpr int kFormatVersion = 1;
constexpr int64_t kIntMax = std::numeric_limits<int>::max();

std::string jsonNumber(double v) { return std::isfinite(v) ? metrics::exactNumber(v) : std::string("null"); }

std::string jsonMetrics(const metrics::MetricSet& m) {
  std::string out = "{";
  for (size_t i = 0; i < m.entries().size(); ++i)
    out += (i ? ", " : "") + jsonQuote(m.entries()[i].first) + ": " + jsonNumber(m.entries()[i].second);
  return out + "}";
}

std::string describe(const EvalSetup& s, const std::vector<EvalRow>& rows) {
  std::set<int> sequences;
  int64_t frames = 0;
  for (const auto& r : rows)
    if (sequences.insert(r.index).second) frames += r.result.frames;
  std::ostringstream out;
  out << "dataset " << s.dataset << ": " << sequences.size() << " of " << s.sequences << " sequences";
  if (s.shard.count > 1) out << " (shard " << s.shard.index << "/" << s.shard.count << ")";
  out << ", " << frames << " frames, " << (s.framesLimit > 0 ? "first " + std::to_string(s.framesLimit) + " frames of each"
                                                              : std::string("whole sequences"))
      << "\nflow for OPW/RTC: " << metricFlowName(s.flow) << "; for TCM: "
      << (s.flow == MetricFlow::Raft ? "RAFT (as the paper)\n" : "DIS (the paper uses RAFT for both)\n");
  return out.str();
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file_ + ": " + what); }
  const Json& member(const Json& v, const char* name) const {
    if (!v.is_object() || !v.contains(name)) fail(std::string("missing \"") + name + "\"");
    return v.at(name);
  }
  // An integer member in [lo, hi] (the range the field's type and meaning allow).
  int64_t integer(const Json& v, const char* name, int64_t lo, int64_t hi) const {
    const auto i = checkpoint::jsonInteger(member(v, name), lo, hi);
    if (!i)
      fail(std::string("\"") + name + "\" is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return *i;
  }
  std::string string(const Json& v, const char* name) const {
    const Json& m = member(v, name);
    if (!m.is_string()) fail(std::string("\"") + name + "\" is not a string");
    return m.get<std::string>();
  }
  const Json& array(const Json& v, const char* name) const {
    const Json& m = member(v, name);
    if (!m.is_array()) fail(std::string("\"") + name + "\" is not a list");
    return m;
  }
  metrics::MetricSet metricSet(const Json& v) const {
    const Json& m = member(v, "metrics");
    if (!m.is_object()) fail("\"metrics\" is not an object");
    metrics::MetricSet out;
    for (const auto& [name, value] : m.items()) {
      if (value.is_null()) out.set(name, std::numeric_limits<double>::quiet_NaN());
      else if (value.is_number()) out.set(name, value.get<double>());
      else fail("metric \"" + name + "\" is not a number");
    }
    return out;
  }

 private:
  std::string file_;
};

bool sameSetup(const EvalSetup& a, const EvalSetup& b) {
  return a.dataset == b.dataset && a.framesLimit == b.framesLimit && a.sequences == b.sequences &&
         a.shard.count == b.shard.count && a.flow == b.flow && a.methods == b.methods;
}

std::string setupText(const EvalSetup& s) {
  std::string methods;
  for (const auto& m : s.methods) methods += (methods.empty() ? "" : ",") + m;
  return s.dataset + ", " + std::to_string(s.sequences) + " sequences, frames limit " + std::to_string(s.framesLimit) +
         ", " + std::to_string(s.shard.count) + " shards, flow " + metricFlowKey(s.flow) + ", methods " + methods;
}

}  // namespace

std::string formatTable(const EvalReport& report, bool perSequence) {
  std::string out = describe(report.setup, report.rows) + "\n";
  const auto summary = report.summary();
  if (summary.empty()) return out + "(no results in this shard)\n";
  out += metrics::formatText(summary, metrics::paperColumns(), "method");
  if (!perSequence) return out;
  for (const auto& method : report.setup.methods) {
    std::vector<metrics::SequenceResult> rows;
    for (const auto& r : report.rows)
      if (r.method == method) rows.push_back(r.result);
    if (!rows.empty()) out += "\n" + method + ":\n" + metrics::formatText(rows, metrics::paperColumns());
  }
  return out;
}

std::string formatCsv(const EvalReport& report) {
  const auto names = metrics::releaseMetricNames();
  std::ostringstream out;
  out << "method,sequence,frames";
  for (const auto& n : names) out << ',' << n;
  out << '\n';
  auto line = [&](const std::string& method, const metrics::SequenceResult& r) {
    out << metrics::csvField(method) << ',' << metrics::csvField(r.name) << ',' << r.frames;
    for (const auto& n : names) out << ',' << metrics::exactNumber(r.metrics.at(n));
    out << '\n';
  };
  for (const auto& r : report.rows) line(r.method, r.result);
  for (auto mean : report.summary()) {
    const std::string method = mean.name;
    mean.name = "(mean)";
    line(method, mean);
  }
  return out.str();
}

std::string formatJson(const EvalReport& report) {
  const EvalSetup& s = report.setup;
  std::ostringstream out;
  out << "{\n  \"bidacl_eval\": " << kFormatVersion << ",\n  \"dataset\": " << jsonQuote(s.dataset)
      << ",\n  \"frames_limit\": " << s.framesLimit << ",\n  \"sequences\": " << s.sequences << ",\n  \"shard\": ["
      << s.shard.index << ", " << s.shard.count << "],\n  \"metric_flow\": " << jsonQuote(metricFlowKey(s.flow))
      << ",\n  \"methods\": [";
  for (size_t i = 0; i < s.methods.size(); ++i) out << (i ? ", " : "") << jsonQuote(s.methods[i]);
  out << "],\n  \"results\": [";
  for (size_t i = 0; i < report.rows.size(); ++i) {
    const EvalRow& r = report.rows[i];
    out << (i ? ",\n" : "\n") << "    {\"method\": " << jsonQuote(r.method) << ", \"index\": " << r.index
        << ", \"sequence\": " << jsonQuote(r.result.name) << ", \"frames\": " << r.result.frames
        << ", \"metrics\": " << jsonMetrics(r.result.metrics) << "}";
  }
  out << (report.rows.empty() ? "" : "\n  ") << "],\n  \"summary\": [";
  const auto summary = report.summary();
  for (size_t i = 0; i < summary.size(); ++i)
    out << (i ? ",\n" : "\n") << "    {\"method\": " << jsonQuote(summary[i].name) << ", \"frames\": " << summary[i].frames
        << ", \"metrics\": " << jsonMetrics(summary[i].metrics) << "}";
  out << (summary.empty() ? "" : "\n  ") << "]\n}\n";
  return out.str();
}

EvalReport parseReport(const std::string& text, const std::string& file) {
  const Reader r(file);
  Json doc;
  try {
    doc = checkpoint::parseJson(text.data(), text.size());
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  if (!doc.is_object() || !doc.contains("bidacl_eval")) r.fail("not a bidacl eval report");
  const int64_t version = r.integer(doc, "bidacl_eval", 0, kIntMax);
  if (version != kFormatVersion)
    r.fail("report format " + std::to_string(version) + ", this bidacl reads " + std::to_string(kFormatVersion));
  EvalReport report;
  EvalSetup& s = report.setup;
  s.dataset = r.string(doc, "dataset");
  s.framesLimit = static_cast<int>(r.integer(doc, "frames_limit", 0, kIntMax));
  s.sequences = static_cast<int>(r.integer(doc, "sequences", 0, kIntMax));
  const Json& shard = r.array(doc, "shard");
  const auto count = shard.size() == 2 ? checkpoint::jsonInteger(shard[1], 1, kIntMax) : std::nullopt;
  const auto index = count ? checkpoint::jsonInteger(shard[0], 0, *count - 1) : std::nullopt;
  if (!index) r.fail("\"shard\" must be [k, N] with 0 <= k < N");
  s.shard = {static_cast<int>(*index), static_cast<int>(*count)};
  const std::string flow = r.string(doc, "metric_flow");
  if (flow != "gt" && flow != "dis" && flow != "raft") r.fail("unknown metric_flow '" + flow + "'");
  s.flow = flow == "gt" ? MetricFlow::GroundTruth : flow == "raft" ? MetricFlow::Raft : MetricFlow::Dis;
  for (const auto& m : r.array(doc, "methods")) {
    if (!m.is_string()) r.fail("\"methods\" must be a list of names");
    s.methods.push_back(m.get<std::string>());
  }
  for (const auto& row : r.array(doc, "results")) {
    EvalRow e;
    e.method = r.string(row, "method");
    if (std::find(s.methods.begin(), s.methods.end(), e.method) == s.methods.end())
      r.fail("a result of method '" + e.method + "', which \"methods\" does not list");
    e.index = static_cast<int>(r.integer(row, "index", 0, kIntMax));
    if (e.index < 0 || e.index >= s.sequences || !s.shard.takes(e.index))
      r.fail("sequence index " + std::to_string(e.index) + " does not belong to shard " + std::to_string(s.shard.index) + "/" +
             std::to_string(s.shard.count) + " of " + std::to_string(s.sequences) + " sequences");
    e.result = {r.string(row, "sequence"), r.metricSet(row), r.integer(row, "frames", 0, kIntMax)};
    report.rows.push_back(std::move(e));
  }
  return report;
}

EvalReport mergeReports(const std::vector<EvalReport>& shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw std::invalid_argument("--merge: no reports given");
  const EvalSetup& first = shards[0].setup;
  std::map<int, std::string> seen;
  for (size_t i = 0; i < shards.size(); ++i) {
    const EvalSetup& s = shards[i].setup;
    if (!sameSetup(s, first))
      throw std::runtime_error(files[i] + " (" + setupText(s) + ") is not a shard of the same evaluation as " + files[0] +
                               " (" + setupText(first) + ")");
    auto [it, fresh] = seen.emplace(s.shard.index, files[i]);
    if (!fresh)
      throw std::runtime_error(files[i] + " and " + it->second + " are both shard " + std::to_string(s.shard.index) + "/" +
                               std::to_string(s.shard.count));
  }
  if (static_cast<int>(seen.size()) != first.shard.count) {
    std::string missing;
    for (int k = 0; k < first.shard.count; ++k)
      if (!seen.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.shard.count);
    throw std::runtime_error("--merge: shard(s) " + missing + " missing");
  }
  EvalReport merged;
  merged.setup = first;
  merged.setup.shard = Shard{};
  for (const auto& method : first.methods) {
    std::map<int, const EvalRow*> byIndex;
    for (const auto& shard : shards)
      for (const auto& r : shard.rows)
        if (r.method == method) byIndex[r.index] = &r;
    for (const auto& [index, row] : byIndex) merged.rows.push_back(*row);
    // Scored shards hold every sequence they take; a dataset without ground truth none.
    if (!byIndex.empty() && static_cast<int>(byIndex.size()) != first.sequences)
      throw std::runtime_error("--merge: " + method + " has results for " + std::to_string(byIndex.size()) + " of " +
                               std::to_string(first.sequences) + " sequences");
  }
  return merged;
}

}  // namespace bidacl::eval
