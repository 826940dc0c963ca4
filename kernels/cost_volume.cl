// IGEV-Stereo's cost volumes at 1/4 resolution, (N, G, D, H, W): explicitly vectorised,
// a work-item takes 16 consecutive columns of one row.

#ifndef CPG
#define CPG 12
#endif

// Group-wise correlation: V[g][d][y][x] = mean over the CPG channels c of group g of
// L[c][y][x] · R[c][y][x − d] for x ≥ d, exactly 0 for x < d. The block's left values
// stay in registers over all D disparities; the last block of a row is moved left to end
// at the row's end (common.cl block_start). Grid: (column blocks, H, N·G).
__kernel void gwc_volume(CTENSOR(l), int l_ns, CTENSOR(r), int r_ns, TENSOR(out), int groups, int D, int H, int W) {
  const int y = get_global_id(1), ng = get_global_id(2);
  if (16 * (int)get_global_id(0) >= W) return;
  const int x0 = block_start(get_global_id(0), W);
  const int n = ng / groups, g = ng % groups, plane = H * W;
  const __global float* lp = PTR(l) + n * l_ns + (g * CPG) * plane + y * W;
  const __global float* rp = PTR(r) + n * r_ns + (g * CPG) * plane + y * W;
  float16 lv[CPG];
#pragma unroll
  for (int c = 0; c < CPG; ++c) lv[c] = load16_clamped(lp + c * plane, x0, W);
  const int16 cols = x0 + LANES16;
  __global float* op = PTR(out) + (long)ng * D * plane + y * W + x0;
  const int count = min(16, W - x0);
  for (int d = 0; d < D; ++d) {
    float16 s = 0.0f;
#pragma unroll
    for (int c = 0; c < CPG; ++c) s += lv[c] * load16_clamped(rp + c * plane, x0 - d, W);
    s = select((float16)(0.0f), s / (float)CPG, cols >= d);
    store16(s, op + (long)d * plane, count);
  }
}

// out[n][c][d] = v[n][c][d] · s[n][c] over each H×W plane: an attention map (N, C, H, W)
// (dense) broadcast over the D frames; v and out with their item strides (channel views
// of concatenations). Grid: (column blocks, H, N·C·D); out may alias v, so blocks must
// not overlap: the last one of a row is partial rather than moved left.
__kernel void scale_frames(CTENSOR(v), int v_ns, CTENSOR(s), TENSOR(out), int out_ns, int C, int D, int H, int W) {
  const int y = get_global_id(1), ncd = get_global_id(2);
  const int x0 = 16 * get_global_id(0);
  if (x0 >= W) return;
  const int plane = H * W, nc = ncd / D, n = nc / C, cd = ncd - n * C * D;
  const int at = cd * plane + y * W;
  const int count = min(16, W - x0);
  const float16 a = load16_clamped(PTR(v) + n * v_ns + at, x0, W);
  const float16 b = load16_clamped(PTR(s) + nc * plane + y * W, x0, W);
  store16(a * b, PTR(out) + n * out_ns + at + x0, count);
}
