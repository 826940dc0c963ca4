#include "video/demo/headline.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bidacl::demo {

const std::vector<HeadlineMetric>& headlineMetrics() {
  static const std::vector<HeadlineMetric> all = {
      {"TEPE", "disp_temp_epe_mean", "px", true, 0, INFINITY},
      {"EPE", "disp_epe_mean", "px", true, 0, INFINITY},
      {"OPW_100", "disp_OPW_100", "m", true, 0, INFINITY},
      {"δ_1px", "disp_epe_bad_1px", "%", true, 0, 100},
      {"TCC", "disp_TCC", "", false, -1, 1},
  };
  return all;
}

namespace {

double checked(const metrics::MetricSet& set, const HeadlineMetric& m, const std::string& who) {
  const double v = set.at(m.key);
  if (!std::isfinite(v) || v < m.lowest || v > m.highest)
    throw std::logic_error(std::string("demo: ") + m.label + " of " + who + " is " + std::to_string(v) +
                           ", outside its range");
  return v;
}

std::string cell(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Pads to `width` display columns (UTF-8 letters such as δ take one column, several
// bytes), with at least two spaces before the next column.
std::string padded(const std::string& s, size_t width) {
  size_t columns = 0;
  for (unsigned char c : s) columns += (c & 0xC0) != 0x80;
  return s + std::string(columns + 2 < width ? width - columns : 2, ' ');
}

}  // namespace

std::string formatHeadline(const metrics::MetricSet& before, const metrics::MetricSet& after,
                           const std::string& beforeName, const std::string& afterName) {
  const size_t w0 = 12, w1 = std::max<size_t>(beforeName.size(), 10) + 2, w2 = std::max<size_t>(afterName.size(), 10) + 2;
  std::string out = padded("metric", w0) + padded(beforeName, w1) + padded(afterName, w2) + padded("change", 10) + "better\n";
  for (const auto& m : headlineMetrics()) {
    const double a = checked(before, m, beforeName), b = checked(after, m, afterName);
    const std::string unit = *m.unit ? std::string(" ") + m.unit : "";
    const std::string change = a != 0 ? cell("%+.1f %%", 100.0 * (b - a) / std::fabs(a)) : std::string("–");
    out += padded(m.label, w0) + padded(cell("%.4f", a) + unit, w1) + padded(cell("%.4f", b) + unit, w2) +
           padded(change, 10) + (m.lowerIsBetter ? "lower" : "higher") + "\n";
  }
  return out;
}

}  // namespace bidacl::demo
