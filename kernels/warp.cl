// Alignment: bilinear sampling of x at p + flow(p) with PyTorch grid_sample semantics
// (align_corners=True: pixel centres at integer coordinates; padding zeros: each of the
// four taps outside the image contributes zero on its own; the helpers are in
// common.cl). A work-item computes the taps of its pixels once and applies them to
// many channels.
//
// Both kernels are explicitly vectorised, 16 pixels of a row per work-item: with a
// smooth flow a block's taps are a few shifted vector loads per channel and row
// (gather16 in common.cl). PoCL left the 2-D warp scalar when it was written one pixel
// per work-item (24 ms per launch on BiDAStereo's right features at 1/4).

// The 2-D warp's work-item applies its taps to WARP_BLOCK channels, for parallelism
// on few rows. Grid: (column blocks, H, N · channel blocks).
#define WARP_BLOCK 16

// out[n] = A(x[n], flow[n mod flow_items]); flow channel 0 = x, 1 = y.
__kernel void warp_bilinear(CTENSOR(x), int x_ns, CTENSOR(flow), int flow_ns, int flow_items,
                            TENSOR(out), int out_ns, int C, int H, int W) {
  const int py = get_global_id(1), blocks = (C + WARP_BLOCK - 1) / WARP_BLOCK;
  const int n = get_global_id(2) / blocks, c0 = (get_global_id(2) % blocks) * WARP_BLOCK;
  if (16 * (int)get_global_id(0) >= W) return;
  const int x0 = block_start(get_global_id(0), W), plane = H * W;
  __global const float* f = PTR(flow) + (n % flow_items) * flow_ns + py * W;
  const float16 px = convert_float16(block_columns(x0, W));
  int16 xa, xb, ya, yb;
  float16 wx0, wx1, wy0, wy1;
  axis_taps16(grid_coordinate16(px + load16_clamped(f, x0, W), W), W, &xa, &xb, &wx0, &wx1);
  axis_taps16(grid_coordinate16((float)py + load16_clamped(f + plane, x0, W), H), H, &ya, &yb, &wy0, &wy1);
  const float16 w00 = wx0 * wy0, w01 = wx1 * wy0, w10 = wx0 * wy1, w11 = wx1 * wy1;
  // One sample row pair for the whole block: each row is a gather16 of its columns. Or
  // two neighbouring pairs, the block's coordinates crossing one row: three gathers, and
  // each lane takes its pair (a smooth vertical flow of a few pixels crosses rows inside
  // many blocks, each of which otherwise loads its four taps lane by lane).
  const bool rows = all(ya == (int16)ya.s0) && all(yb == (int16)yb.s0);
  const int top = hmin16(ya);
  const bool rowPairs = !rows && all(yb == ya + 1) && all(ya <= top + 1);
  const int16 upper = ya == top;
  const gather16 g = make_gather16(xa, xb, x0, W);
  const int16 i00 = ya * W + xa, i01 = ya * W + xb, i10 = yb * W + xa, i11 = yb * W + xb;
  __global const float* src = PTR(x) + n * x_ns + c0 * plane;
  __global float* dst = PTR(out) + n * out_ns + c0 * plane + py * W + x0;
  for (int k = 0; k < min(WARP_BLOCK, C - c0); ++k, src += plane, dst += plane) {
    float16 r;
    if (rows) {
      float16 v00, v01, v10, v11;
      gather16_taps(src + ya.s0 * W, &g, &v00, &v01);
      gather16_taps(src + yb.s0 * W, &g, &v10, &v11);
      r = v00 * w00 + v01 * w01 + v10 * w10 + v11 * w11;
    } else if (rowPairs) {
      float16 a0, a1, b0, b1, c0, c1;
      gather16_taps(src + top * W, &g, &a0, &a1);
      gather16_taps(src + (top + 1) * W, &g, &b0, &b1);
      gather16_taps(src + (top + 2) * W, &g, &c0, &c1);
      r = select(b0, a0, upper) * w00 + select(b1, a1, upper) * w01 + select(c0, b0, upper) * w10 +
          select(c1, b1, upper) * w11;
    } else {
      r = load16_at(src, i00) * w00 + load16_at(src, i01) * w01 + load16_at(src, i10) * w10 +
          load16_at(src, i11) * w11;
    }
    store16(r, dst, W - x0);
  }
}

// out[n] sampled at (x + d(p), y), d = channel 0 of disp[n mod disp_items]: the vertical
// coordinate stays on the pixel row (its round trip is left out: it can only put an
// ulp-sized weight on the next row), so only the two horizontal taps remain.
__kernel void warp_horizontal(CTENSOR(x), int x_ns, CTENSOR(disp), int disp_ns, int disp_items,
                              TENSOR(out), int out_ns, int C, int H, int W) {
  const int py = get_global_id(1), n = get_global_id(2);
  if (16 * (int)get_global_id(0) >= W) return;
  const int x0 = block_start(get_global_id(0), W), plane = H * W;
  const float16 d = load16_clamped(PTR(disp) + (n % disp_items) * disp_ns + py * W, x0, W);
  int16 xa, xb;
  float16 w0, w1;
  axis_taps16(grid_coordinate16(convert_float16(block_columns(x0, W)) + d, W), W, &xa, &xb, &w0, &w1);
  const gather16 g = make_gather16(xa, xb, x0, W);
  __global const float* src = PTR(x) + n * x_ns + py * W;
  __global float* dst = PTR(out) + n * out_ns + py * W + x0;
  for (int c = 0; c < C; ++c, src += plane, dst += plane) {
    float16 v0, v1;
    gather16_taps(src, &g, &v0, &v1);
    store16(v0 * w0 + v1 * w1, dst, W - x0);
  }
}
