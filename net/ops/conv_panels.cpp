#include "net/ops/conv_panels.h"

#include <string>

namespace bidacl::ops {

ocl::Kernel panelProducts(ocl::Runtime& rt, int ob, int kt, Act act, bool residual, bool im2col) {
  return rt.kernel("conv_panels", "panel_products",
                   epilogueOptions(act, residual) + " -DOB=" + std::to_string(ob) +
                       " -DKT=" + std::to_string(kt) + " -DIM2COL=" + (im2col ? "1" : "0"));
}

}  // namespace bidacl::ops
