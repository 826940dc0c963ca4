#include "net/ops/conv_panels.h"

#include <string>

namespace bidacl::ops {

ocl::Kernel panelProducts(ocl::Runtime& rt, int ob, int kt, Act act, bool residual, PanelLayout layout, int strip) {
  return rt.kernel("conv_panels", "panel_products",
                   epilogueOptions(act, residual) + " -DOB=" + std::to_string(ob) +
                       " -DKT=" + std::to_string(kt) + " -DLAYOUT=" + std::to_string(static_cast<int>(layout)) +
                       " -DSTRIP=" + std::to_string(strip));
}

}  // namespace bidacl::ops
