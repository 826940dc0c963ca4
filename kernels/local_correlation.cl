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

// The work-item's block: 16 pixels of row py from column x0, against right item z =
// m·N + n; rows holds the window's edge-replicated rows (times W).
typedef struct {
  int x0, py, z, m, n, plane;
  int rows[WIN_H];
} tfcl_block;

inline __attribute__((always_inline)) tfcl_block block_of(int N, int H, int W) {
  tfcl_block b;
  b.x0 = block_start(get_global_id(0), W);
  b.py = get_global_id(1);
  b.z = get_global_id(2);
  b.m = b.z / N;
  b.n = b.z % N;
  b.plane = H * W;
#pragma unroll
  for (int r = 0; r < WIN_H; ++r) b.rows[r] = clamp(b.py + r - WIN_H / 2, 0, H - 1) * W;
  return b;
}

// How R' is sampled along one window row, per half of its span: the half's columns
// clamp(start + l) are sampled as the in-row block at `first` (shifted loads for a
// smooth disparity) and, at the borders, permuted into place.
typedef struct {
  gather16 g[2];
  float16 w0[2], w1[2];
  bool moved[2];
  uint16 sel[2];
} sampled_row;

// The span pair of window row r for channel plane rp: R' = r (sampled null) or r sampled.
inline __attribute__((always_inline)) void span_pair(__global const float* rp, const tfcl_block* b,
                                                     const sampled_row* sampled, int r, int W, float16* s) {
#pragma unroll
  for (int h = 0; h < 2; ++h) {
    if (!sampled) {
      s[h] = load16_clamped(rp + b->rows[r], b->x0 - REACH + 16 * h, W);
      continue;
    }
    const sampled_row* t = &sampled[r];
    float16 v0, v1;
    gather16_taps(rp + b->rows[r], &t->g[h], &v0, &v1);
    s[h] = v0 * t->w0[h] + v1 * t->w1[h];
    if (t->moved[h]) s[h] = shuffle(s[h], t->sel[h]);
  }
}

// The block's mean over C of l · R' for every window tap, stored.
inline __attribute__((always_inline)) void correlate(const tfcl_block* b, __global const float* lp,
                                                     __global const float* rp, const sampled_row* sampled,
                                                     __global float* o, int C, int W) {
  float16 acc[WIN_H * WIN_W];
#pragma unroll
  for (int k = 0; k < WIN_H * WIN_W; ++k) acc[k] = 0.0f;
  for (int c = 0; c < C; ++c, lp += b->plane, rp += b->plane) {
    const float16 lv = load16_clamped(lp, b->x0, W);
#pragma unroll
    for (int r = 0; r < WIN_H; ++r) {
      float16 s[2];
      span_pair(rp, b, sampled, r, W, s);
      accumulate_row(lv, s[0], s[1], r, acc);
    }
  }
  store_mean(acc, o, b->plane, C, W - b->x0);
}

// Without sampling: R' = r.
__kernel void local_correlation(CTENSOR(l), int l_ns, CTENSOR(r), int r_ns, TENSOR(out), int out_ns, int N, int C,
                                int H, int W) {
  const tfcl_block b = block_of(N, H, W);
  correlate(&b, PTR(l) + b.n * l_ns + b.py * W, PTR(r) + b.z * r_ns, 0,
            PTR(out) + b.n * out_ns + 9 * b.m * b.plane + b.py * W + b.x0, C, W);
}

// TFCL as the release computes it: R' = r sampled at (q.x + d(q), q.y) as warp_horizontal
// (kernels/warp.cl) does, with the same operations, then edge-replicated; the sampled
// map is never stored. disp item n, channel 0.
__kernel void warp_local_correlation(CTENSOR(l), int l_ns, CTENSOR(r), int r_ns, CTENSOR(disp), int disp_ns,
                                     TENSOR(out), int out_ns, int N, int C, int H, int W) {
  const tfcl_block b = block_of(N, H, W);
  sampled_row sampled[WIN_H];
#pragma unroll
  for (int r = 0; r < WIN_H; ++r) {
    __global const float* drow = PTR(disp) + b.n * disp_ns + b.rows[r];
#pragma unroll
    for (int h = 0; h < 2; ++h) {
      const int start = b.x0 - REACH + 16 * h, first = clamp(start, 0, max(W - 16, 0));
      int16 ia, ib;
      axis_taps16(grid_coordinate16(convert_float16(block_columns(first, W)) + load16_clamped(drow, first, W), W), W,
                  &ia, &ib, &sampled[r].w0[h], &sampled[r].w1[h]);
      sampled[r].g[h] = make_gather16(ia, ib, first, W);
      sampled[r].moved[h] = first != start;
      sampled[r].sel[h] = convert_uint16(clamp(start + LANES16, (int16)0, (int16)(W - 1)) - first);
    }
  }
  correlate(&b, PTR(l) + b.n * l_ns + b.py * W, PTR(r) + b.z * r_ns, sampled,
            PTR(out) + b.n * out_ns + 9 * b.m * b.plane + b.py * W + b.x0, C, W);
}
