#pragma once
#include <string>

#include "net/reference/host_tensor.h"

namespace bidacl::test {

// A golden tensor (../shared/golden/<folder>/<file>, or its committed copy under
// tests/fixtures/golden/<folder>/<file> on a clone without ../shared). Empty, with a
// message saying what is skipped, when neither exists.
ref::HostTensor golden(const std::string& folder, const std::string& file);

// The parity bar of the network issues: max |ours − golden| ≤ rel · max |golden|, shapes
// equal (element counts equal when the golden adds unit dimensions). Reports both numbers
// and returns their ratio.
double checkParity(const std::string& what, const ref::HostTensor& ours, const ref::HostTensor& golden,
                 double rel = 1e-4);

}  // namespace bidacl::test
