#include "video/metrics/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "net/checkpoint/json.h"

namespace bidacl::metrics {
namespace {

std::string number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Display width of UTF-8 text (the labels hold δ): count the non-continuation bytes.
size_t displayWidth(const std::string& s) {
  return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string padLeft(const std::string& s, size_t width) {
  const size_t w = displayWidth(s);
  return std::string(width > w ? width - w : 0, ' ') + s;
}

}  // namespace

const std::vector<Column>& paperColumns() {
  static const std::vector<Column> columns = {
      {"OPW_100", "disp_OPW_100"},          {"OPW_30", "disp_OPW_30"},
      {"RTC", "disp_RTC"},                  {"TCC", "disp_TCC"},
      {"TCM", "disp_TCM"},                  {"δ^t_1px", "disp_temp_epe_bad_1px"},
      {"δ^t_3px", "disp_temp_epe_bad_3px"}, {"TEPE", "disp_temp_epe_mean"},
      {"EPE", "disp_epe_mean"},             {"δ_1px", "disp_epe_bad_1px"},
      {"δ_3px", "disp_epe_bad_3px"}};
  return columns;
}

std::vector<Column> releaseColumns() {
  std::vector<Column> columns;
  for (const auto& name : releaseMetricNames()) columns.push_back({name, name});
  return columns;
}

std::string exactNumber(double v) { return number("%.17g", v); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string formatText(const std::vector<SequenceResult>& rows, const std::vector<Column>& columns,
                       const std::string& rowLabel) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> header = {rowLabel, "frames"};
  for (const auto& c : columns) header.push_back(c.label);
  cells.push_back(header);
  for (const auto& r : rows) {
    std::vector<std::string> line = {r.name, std::to_string(r.frames)};
    for (const auto& c : columns) line.push_back(number("%.4f", r.metrics.at(c.key)));
    cells.push_back(line);
  }
  std::vector<size_t> width(header.size(), 0);
  for (const auto& line : cells)
    for (size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], displayWidth(line[i]));
  std::ostringstream out;
  for (const auto& line : cells) {
    out << line[0] << std::string(width[0] - displayWidth(line[0]), ' ');
    for (size_t i = 1; i < line.size(); ++i) out << "  " << padLeft(line[i], width[i]);
    out << '\n';
  }
  return out.str();
}

std::string formatCsv(const std::vector<SequenceResult>& rows, const std::vector<Column>& columns,
                      const std::string& rowLabel) {
  std::ostringstream out;
  out << csvField(rowLabel) << ",frames";
  for (const auto& c : columns) out << ',' << csvField(c.key);
  out << '\n';
  for (const auto& r : rows) {
    out << csvField(r.name) << ',' << r.frames;
    for (const auto& c : columns) out << ',' << exactNumber(r.metrics.at(c.key));
    out << '\n';
  }
  return out.str();
}

std::string formatJson(const std::vector<SequenceResult>& rows, const std::vector<Column>& columns) {
  std::ostringstream out;
  out << "[\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    out << "  {\"sequence\": " << checkpoint::jsonQuote(r.name) << ", \"frames\": " << r.frames << ", \"metrics\": {";
    for (size_t j = 0; j < columns.size(); ++j) {
      const double v = r.metrics.at(columns[j].key);
      out << (j ? ", " : "") << checkpoint::jsonQuote(columns[j].key) << ": "
          << (std::isfinite(v) ? exactNumber(v) : std::string("null"));
    }
    out << "}}" << (i + 1 < rows.size() ? "," : "") << '\n';
  }
  out << "]\n";
  return out.str();
}

}  // namespace bidacl::metrics
