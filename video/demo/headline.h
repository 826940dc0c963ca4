#pragma once
#include <string>
#include <vector>

#include "video/metrics/metric_set.h"

namespace bidacl::demo {

// One metric of the demo's short table: how it is printed, which way is better and the
// range its values can take (a value outside it is a bug, not a result).
struct HeadlineMetric {
  const char* label;
  const char* key;  // the release's metric name
  const char* unit;
  bool lowerIsBetter;
  double lowest, highest;
};

// TEPE, EPE, OPW_100, δ_1px, TCC.
const std::vector<HeadlineMetric>& headlineMetrics();

// The table: one line per metric with both values, the better direction and the change
// from `before` to `after` in %. Throws std::logic_error naming the metric when a value
// is not finite or outside its range.
std::string formatHeadline(const metrics::MetricSet& before, const metrics::MetricSet& after,
                           const std::string& beforeName, const std::string& afterName);

}  // namespace bidacl::demo
