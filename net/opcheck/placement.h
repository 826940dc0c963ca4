#pragma once
#include "net/opcheck/harness.h"

namespace bidacl::opcheck {

// A case's tensor as the harness placed it on the device: `view` is what the op sees,
// channels [before, before + C) of `wide`, whose initial values `initial` holds (empty
// for a dense output, which starts uninitialised).
struct Placed {
  ocl::Tensor wide, view;
  HostTensor initial;
  int64_t before = 0, after = 0;
};

// An input holding h, as the view `a` declares (random values around it).
Placed placeInput(ocl::Runtime& rt, std::mt19937& rng, const HostTensor& h, const Arg& a);
// A fresh output of `a`'s shape (a view inside random values in ±7, or a dense tensor).
Placed placeOutput(ocl::Runtime& rt, std::mt19937& rng, const Arg& a);
// The whole of p's tensor against `expected` in the view and the initial values outside
// it (so writes outside the view are caught). flat: compare values only (the op chose the layout).
CaseResult checkPlaced(ocl::Queue& q, const Placed& p, const HostTensor& expected, double tol, bool flat = false);

}  // namespace bidacl::opcheck
