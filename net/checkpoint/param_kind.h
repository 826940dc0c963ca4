#pragma once
#include <string>

namespace bidacl::checkpoint {

// What a state-dict entry is, from its key, as docs/release-conventions.md#parameter-counts
// counts parameters: running
// statistics and batch counters are state-dict entries but not learnable parameters.
enum class ParamKind { Learnable, Statistic, Counter };

inline bool keyEndsWith(const std::string& key, const std::string& suffix) {
  return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline ParamKind paramKindOfKey(const std::string& key) {
  if (keyEndsWith(key, "num_batches_tracked")) return ParamKind::Counter;
  if (keyEndsWith(key, "running_mean") || keyEndsWith(key, "running_var")) return ParamKind::Statistic;
  return ParamKind::Learnable;
}

}  // namespace bidacl::checkpoint
