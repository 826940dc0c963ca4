#pragma once
#include <vector>

#include "net/opcheck/harness.h"

namespace bidacl::opcheck {

// The alignment filter's op cases (the video layer's; net/opcheck holds the engine's).
std::vector<OpCase> alignmentFilterCases();

// The engine's cases (allCases) and the video layer's: what `bidacl selftest` checks.
std::vector<OpCase> allCasesWithVideo();

}  // namespace bidacl::opcheck
