// BiDAStereo's TFCL local correlation (models/core/corr.py, TFCL): out[9m + k](p) = mean over C of
// l(p)·R'(p + r_k) for right item m·N + n against left item n, R' edge-replicated; the
// window (WIN_H × WIN_W = 1×9 or 3×3, a build option) has k = row·WIN_W + col.
//
// Explicitly vectorised: a work-item takes 16 consecutive pixels of a row and loops over
// the channels. For each window row it forms R' at the 16 + 2·REACH columns
// clamp(x0 − REACH + j) as two 16-lane vectors (the edge replication is the clamp);
// the taps of that row are then permutes of the pair. Grid: (ceil(W/16), H, M·N).

#define REACH (WIN_W / 2)

// acc[r·WIN_W + col] += l · R'(x + col − REACH) for the window row r, from the span pair.
inline __attribute__((always_inline)) void accumulate_row(float16 lv, float16 sa, float16 sb, int r, float16* acc) {
#pragma unroll
  for (int col = 0; col < WIN_W; ++col) acc[r * WIN_W + col] += lv * shuffle2(sa, sb, convert_uint16(LANES16 + col));
}

inline __attribute__((always_inline)) void store_mean(const float16* acc, __global float* o, int plane, int C, int n) {
#pragma unroll
  for (int k = 0; k < WIN_H * WIN_W; ++k) store16(acc[k] / (float)C, o + k * plane, n);
}

// Without sampling: R' = r.
__kernel void local_correlation(CTENSOR(l), int l_ns, CTENSOR(r), int r_ns, TENSOR(out), int out_ns, int N, int C,
                                int H, int W) {
  const int x0 = block_start(get_global_id(0), W), py = get_global_id(1), z = get_global_id(2);
  const int m = z / N, n = z % N, plane = H * W;
  int rows[WIN_H];
#pragma unroll
  for (int r = 0; r < WIN_H; ++r) rows[r] = clamp(py + r - WIN_H / 2, 0, H - 1) * W;
  __global const float* lp = PTR(l) + n * l_ns + py * W;
  __global const float* rp = PTR(r) + z * r_ns;
  float16 acc[WIN_H * WIN_W];
#pragma unroll
  for (int k = 0; k < WIN_H * WIN_W; ++k) acc[k] = 0.0f;
  for (int c = 0; c < C; ++c, lp += plane, rp += plane) {
    const float16 lv = load16_clamped(lp, x0, W);
#pragma unroll
    for (int r = 0; r < WIN_H; ++r)
      accumulate_row(lv, load16_clamped(rp + rows[r], x0 - REACH, W), load16_clamped(rp + rows[r], x0 - REACH + 16, W),
                     r, acc);
  }
  store_mean(acc, PTR(out) + n * out_ns + 9 * m * plane + py * W + x0, plane, C, W - x0);
}

// TFCL as the release computes it: R' = r sampled at (q.x + d(q), q.y) as warp_horizontal
// (kernels/warp.cl) does, with the same operations, then edge-replicated; the sampled
// map is never stored. disp item n, channel 0.
__kernel void warp_local_correlation(CTENSOR(l), int l_ns, CTENSOR(r), int r_ns, CTENSOR(disp), int disp_ns,
                                     TENSOR(out), int out_ns, int N, int C, int H, int W) {
  const int x0 = block_start(get_global_id(0), W), py = get_global_id(1), z = get_global_id(2);
  const int m = z / N, n = z % N, plane = H * W;
  int rows[WIN_H];
  gather16 g[WIN_H][2];
  float16 w0[WIN_H][2], w1[WIN_H][2];
  bool moved[WIN_H][2];
  uint16 sel[WIN_H][2];
#pragma unroll
  for (int r = 0; r < WIN_H; ++r) {
    rows[r] = clamp(py + r - WIN_H / 2, 0, H - 1) * W;
    __global const float* drow = PTR(disp) + n * disp_ns + rows[r];
#pragma unroll
    for (int h = 0; h < 2; ++h) {
      // The half's columns clamp(start + l) are sampled as the in-row block at `first`
      // (shifted loads for a smooth disparity) and, at the borders, permuted into place.
      const int start = x0 - REACH + 16 * h, first = clamp(start, 0, max(W - 16, 0));
      int16 ia, ib;
      axis_taps16(grid_coordinate16(convert_float16(block_columns(first, W)) + load16_clamped(drow, first, W), W), W,
                  &ia, &ib, &w0[r][h], &w1[r][h]);
      g[r][h] = make_gather16(ia, ib, first, W);
      moved[r][h] = first != start;
      sel[r][h] = convert_uint16(clamp(start + LANES16, 0, W - 1) - first);
    }
  }
  __global const float* lp = PTR(l) + n * l_ns + py * W;
  __global const float* rp = PTR(r) + z * r_ns;
  float16 acc[WIN_H * WIN_W];
#pragma unroll
  for (int k = 0; k < WIN_H * WIN_W; ++k) acc[k] = 0.0f;
  for (int c = 0; c < C; ++c, lp += plane, rp += plane) {
    const float16 lv = load16_clamped(lp, x0, W);
#pragma unroll
    for (int r = 0; r < WIN_H; ++r) {
      float16 s[2];
#pragma unroll
      for (int h = 0; h < 2; ++h) {
        float16 v0, v1;
        gather16_taps(rp + rows[r], &g[r][h], &v0, &v1);
        s[h] = v0 * w0[r][h] + v1 * w1[r][h];
        if (moved[r][h]) s[h] = shuffle(s[h], sel[r][h]);
      }
      accumulate_row(lv, s[0], s[1], r, acc);
    }
  }
  store_mean(acc, PTR(out) + n * out_ns + 9 * m * plane + py * W + x0, plane, C, W - x0);
}
