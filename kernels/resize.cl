// Bilinear resizing of H×W planes as PyTorch's upsample_bilinear2d computes it: the
// source coordinate of output index d is ratio·(d + off) − off, clamped at 0
// (align_corners=True: off = 0, ratio = (in−1)/(out−1); False: off = ½), the lower tap
// min(⌊s⌋, in−1), the upper one clamped to the last index. Values are multiplied by
// value_scale (flows change units with the resolution). Coordinates are computed in
// float exactly as PyTorch does, with no multiply-add contraction, so the weights match
// its float kernels bit for bit (one ulp of a coordinate near 100 is ≈1e-5 of a pixel,
// visible in the result).
#pragma OPENCL FP_CONTRACT OFF

// The two taps of output index d along one axis and the upper one's weight; defined
// for one index and for 16, with the same operations lane by lane.
#define DEFINE_SOURCE_TAPS(NAME, I, F, TO_I, TO_F)                                       \
  inline void NAME(I d, float ratio, float off, int size, I* i0, I* i1, F* l) {         \
    const F s = fmax(ratio * (TO_F(d) + off) - off, 0.0f);                              \
    *i0 = min(TO_I(s), (I)(size - 1));                                                  \
    *i1 = min(*i0 + 1, (I)(size - 1));                                                  \
    *l = clamp(s - TO_F(*i0), 0.0f, 1.0f);                                              \
  }
DEFINE_SOURCE_TAPS(source_taps, int, float, (int), (float))
DEFINE_SOURCE_TAPS(source_taps16, int16, float16, convert_int16, convert_float16)

// Work-item (block of 16 output columns, output row, plane): one row's taps are shared,
// the columns' taps are vectors, and the four gathers are load16_at (PoCL left the
// one-output-per-work-item form scalar: 5 ns per output).
__kernel void resize_bilinear(CTENSOR(x), TENSOR(out), int h, int w, int oh, int ow, float ry, float rx, float off,
                              float value_scale) {
  const int oy = get_global_id(1), q = get_global_id(2);
  if (16 * (int)get_global_id(0) >= ow || oy >= oh) return;
  const int ox0 = block_start(get_global_id(0), ow);
  int y0, y1;
  float ly;
  source_taps(oy, ry, off, h, &y0, &y1, &ly);
  int16 x0, x1;
  float16 lx;
  source_taps16(block_columns(ox0, ow), rx, off, w, &x0, &x1, &lx);
  __global const float* r0 = PTR(x) + (q * h + y0) * w;
  __global const float* r1 = PTR(x) + (q * h + y1) * w;
  const float16 top = (1.0f - lx) * load16_at(r0, x0) + lx * load16_at(r0, x1);
  const float16 bottom = (1.0f - lx) * load16_at(r1, x0) + lx * load16_at(r1, x1);
  store16(value_scale * ((1.0f - ly) * top + ly * bottom), PTR(out) + (q * oh + oy) * ow + ox0, ow - ox0);
}
