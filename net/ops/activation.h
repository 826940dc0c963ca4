#pragma once
#include <string>

namespace bidacl::ops {
// Epilogues fused into kernels; the values match the ACT_* codes of kernels/common.cl.
enum class Act : int { None = 0, ReLU = 1, LeakyReLU01 = 2, GELU = 3, Sigmoid = 4, Tanh = 5, ReLU6 = 6,
                       LeakyReLU001 = 7 };  // LeakyReLU01: slope 0.1; LeakyReLU001: 0.01, PyTorch's default (IGEV)

// The build option that selects the epilogue in a kernel program.
inline std::string actOption(Act a) { return "-DACT=" + std::to_string(static_cast<int>(a)); }
// The same with HAS_RES, for the kernels whose epilogue may add a residual first.
inline std::string epilogueOptions(Act a, bool residual) {
  return actOption(a) + " -DHAS_RES=" + (residual ? "1" : "0");
}
}  // namespace bidacl::ops
