#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {

// Shared by the sampling, correlation and upsampling launchers: checks of the inputs a
// per-pixel gather kernel reads, and its launch shape.

// Throws unless t is a rank-4 tensor; returns its dims as ints.
struct Dims4 {
  int n, c, h, w;
};
Dims4 dims4(const char* op, const ocl::Tensor& t, const char* name);

// Throws if out and in share storage with overlapping element ranges (a gather that
// writes where it still reads would see its own output).
void requireNoOverlap(const char* op, const ocl::Tensor& in, const ocl::Tensor& out, const char* inName);

// The batch stride as a kernel argument.
cl_int strideArg(const ocl::Tensor& t, const char* op);

// Work-group size along a row of `width` pixels: whole rows when they are short, so
// small maps do not launch mostly idle work-items.
size_t rowLocal(int width);

// Work-items along a row of `width` pixels for the explicitly vectorised gathers, 16
// pixels each (the last one may overlap its neighbour: block_start in common.cl).
size_t pixelBlocks(int width);

}  // namespace bidacl::ops
