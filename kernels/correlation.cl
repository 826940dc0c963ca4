// Correlation volumes and their lookups (RAFT family).

#ifndef RADIUS
#define RADIUS 4
#endif
#define TAPS (2 * RADIUS + 1)

// Correlation volumes as batched products vol[b][p][q] = scale · Σ_c A[b][c][p] · B[b][c][q]
// (both operands channel-major, as feature maps are). Batch b = outer·inner + i with
// operand offsets outer·ns + i·step: RAFT's volume has one batch per image (inner 1),
// RAFT-Stereo's one per image row (inner H, step W). Explicitly vectorised: a
// work-item accumulates a tile of GP query pixels × 2·16 second-map pixels in 2·GP
// vector accumulators (per channel two vector loads of B, GP broadcasts of A).
// Grid: (ceil(Q/32), ceil(P/GP), batches).
#define GP 8
#define GQ 32

// 16 values of b starting at q0, indices clamped below Q (a tile's tail).
inline float16 load_tail(__global const float* b, int q0, int Q) {
  float v[16];
#pragma unroll
  for (int i = 0; i < 16; ++i) v[i] = b[min(q0 + i, Q - 1)];
  return vload16(0, v);
}

__kernel void volume_gemm(CTENSOR(a), int a_ns, int a_step, int a_cs, CTENSOR(b), int b_ns, int b_step, int b_cs,
                          TENSOR(vol), int inner, int C, int P, int Q, float scale) {
  const int q0 = get_global_id(0) * GQ, p0 = get_global_id(1) * GP, bi = get_global_id(2);
  if (q0 >= Q || p0 >= P) return;
  const int outer = bi / inner, i = bi % inner;
  __global const float* ap = PTR(a) + outer * a_ns + i * a_step;
  __global const float* bp = PTR(b) + outer * b_ns + i * b_step + q0;
  int pi[GP];
#pragma unroll
  for (int k = 0; k < GP; ++k) pi[k] = min(p0 + k, P - 1);
  float16 lo[GP], hi[GP];
#pragma unroll
  for (int k = 0; k < GP; ++k) lo[k] = hi[k] = 0.0f;
  if (q0 + GQ <= Q) {
    for (int c = 0; c < C; ++c, ap += a_cs, bp += b_cs) {
      const float16 b0 = vload16(0, bp), b1 = vload16(1, bp);
#pragma unroll
      for (int k = 0; k < GP; ++k) {
        const float av = ap[pi[k]];
        lo[k] += av * b0;
        hi[k] += av * b1;
      }
    }
  } else {
    for (int c = 0; c < C; ++c, ap += a_cs, bp += b_cs) {
      const float16 b0 = load_tail(bp, 0, Q - q0), b1 = load_tail(bp, 16, Q - q0);
#pragma unroll
      for (int k = 0; k < GP; ++k) {
        const float av = ap[pi[k]];
        lo[k] += av * b0;
        hi[k] += av * b1;
      }
    }
  }
  __global float* o = PTR(vol) + ((long)bi * P + p0) * Q + q0;
  // (No `break` in this loop: PoCL's compiler then warns that it cannot unroll it.)
#pragma unroll
  for (int k = 0; k < GP; ++k) {
    __global float* row = o + (long)k * Q;
    const bool full = q0 + GQ <= Q;
    if (p0 + k < P && full) {
      vstore16(lo[k] * scale, 0, row);
      vstore16(hi[k] * scale, 1, row);
    } else if (p0 + k < P) {
      float t[GQ];
      vstore16(lo[k] * scale, 0, t);
      vstore16(hi[k] * scale, 1, t);
      for (int j = 0; q0 + j < Q; ++j) row[j] = t[j];
    }
  }
}

// avg_pool2d(kernel = stride = (KH, 2)) of planes of h×w into (h/KH)×(w/2), floor sizes:
// KH = 2 pools RAFT's volume over the second map's positions, KH = 1 RAFT-Stereo's along x2.
// Sums in PyTorch's order (row by row) before dividing.
__kernel void pool_planes(CTENSOR(src), TENSOR(dst), int h, int w, int oh, int ow, int kh) {
  const int x = get_global_id(0), y = get_global_id(1), plane = get_global_id(2);
  if (x >= ow || y >= oh) return;
  __global const float* s = PTR(src) + (long)plane * h * w + (y * kh) * w + 2 * x;
  float sum = s[0] + s[1];
  if (kh == 2) sum = sum + s[w] + s[w + 1];
  PTR(dst)[(long)plane * oh * ow + y * ow + x] = sum / (float)(2 * kh);
}

// The taps of RAFT's lookup window along one axis of a level: for offset d, the two
// indices and weights of coordinate c + d − RADIUS, each through the coordinate round
// trip of RAFT's bilinear_sampler (normalised by the level's size and back).
inline void window_taps(float c, int size, int* i0, int* i1, float* w0, float* w1) {
#pragma unroll
  for (int d = 0; d < TAPS; ++d)
    axis_taps(grid_coordinate(c + (float)(d - RADIUS), size), size, &i0[d], &i1[d], &w0[d], &w1[d]);
}

// The lookup window of query pixel (px, py) of item n (of H1×W1 query pixels) on a level
// of h×w: centre (p + flow(p))/2^level, its taps along x and along y.
typedef struct {
  int x0[TAPS], x1[TAPS], y0[TAPS], y1[TAPS];
  float wx0[TAPS], wx1[TAPS], wy0[TAPS], wy1[TAPS];
} lookup_window;

inline __attribute__((always_inline)) void pixel_window(__global const float* flow, int flow_ns, int n, int px,
                                                        int py, int H1, int W1, int h, int w, int level,
                                                        lookup_window* t) {
  __global const float* f = flow + n * flow_ns + py * W1 + px;
  const float inv = 1.0f / (float)(1 << level);
  window_taps(((float)px + f[0]) * inv, w, t->x0, t->x1, t->wx0, t->wx1);
  window_taps(((float)py + f[H1 * W1]) * inv, h, t->y0, t->y1, t->wy0, t->wy1);
}

// RAFT's lookup of one level: out[level·TAPS² + (dx+R)·TAPS + (dy+R)] = the level's
// plane of query pixel p sampled at c + (dx, dy), c = (p + flow(p))/2^level, with
// grid_sample's four taps (zeros outside). The taps along x depend on dx only and those
// along y on dy only, so each axis is resolved once per offset. Work-item (block of 16
// pixels from block_start, y, n), explicitly vectorised (PoCL left the one-pixel form
// scalar): each lane gathers from its own plane.
__kernel void corr_lookup(CTENSOR(vol), CTENSOR(flow), int flow_ns, TENSOR(out), int out_ns, int H1, int W1,
                          int h, int w, int level) {
  const int py = get_global_id(1), n = get_global_id(2);
  if (16 * (int)get_global_id(0) >= W1) return;
  const int x0 = block_start(get_global_id(0), W1), plane1 = H1 * W1;
  const int16 col = block_columns(x0, W1) - x0;  // lanes past a row narrower than 16: its last pixel
  __global const float* f = PTR(flow) + n * flow_ns + py * W1;
  const float inv = 1.0f / (float)(1 << level);
  const float16 cx = (convert_float16(x0 + col) + load16_clamped(f, x0, W1)) * inv;
  const float16 cy = ((float)py + load16_clamped(f + plane1, x0, W1)) * inv;
  int16 xa[TAPS], xb[TAPS], ya[TAPS], yb[TAPS];
  float16 wxa[TAPS], wxb[TAPS], wya[TAPS], wyb[TAPS];
  for (int d = 0; d < TAPS; ++d) {
    axis_taps16(grid_coordinate16(cx + (float)(d - RADIUS), w), w, &xa[d], &xb[d], &wxa[d], &wxb[d]);
    axis_taps16(grid_coordinate16(cy + (float)(d - RADIUS), h), h, &ya[d], &yb[d], &wya[d], &wyb[d]);
  }
  // Each lane's own plane of the volume.
  __global const float* v = PTR(vol) + ((long)n * plane1 + py * W1 + x0) * h * w;
  const int16 planes = col * (h * w);
  __global float* o = PTR(out) + n * out_ns + level * TAPS * TAPS * plane1 + py * W1 + x0;
  for (int dy = 0; dy < TAPS; ++dy) {
    const int16 r0 = planes + ya[dy] * w, r1 = planes + yb[dy] * w;
    for (int dx = 0; dx < TAPS; ++dx) {
      const float16 s =
          load16_at(v, r0 + xa[dx]) * (wxa[dx] * wya[dy]) + load16_at(v, r0 + xb[dx]) * (wxb[dx] * wya[dy]) +
          load16_at(v, r1 + xa[dx]) * (wxa[dx] * wyb[dy]) + load16_at(v, r1 + xb[dx]) * (wxb[dx] * wyb[dy]);
      store16(s, o + (dx * TAPS + dy) * plane1, W1 - x0);
    }
  }
}

// ---- The same lookup computed from the features (no volume) ----
// Features are stored channel-last, (N, h, w, C), so a correlation is a contiguous dot
// product. Level i of the second map is level i−1 average-pooled 2×2 (floor sizes),
// which is SEA-RAFT's ×0.5 bilinear resize exactly and, the correlation being linear in
// it, RAFT's pooling of the volume.

// dst[n][p][c] = src[n][c][p] for the p < HW pixels of a map.
__kernel void to_channel_last(CTENSOR(src), int src_ns, TENSOR(dst), int C, int HW) {
  const int c = get_global_id(0), p = get_global_id(1), n = get_global_id(2);
  if (c >= C) return;
  PTR(dst)[((long)n * HW + p) * C + c] = PTR(src)[n * src_ns + c * HW + p];
}

// One level from the one below, both channel-last: dst (N, oh, ow, C), src (N, h, w, C).
__kernel void pool_channel_last(CTENSOR(src), TENSOR(dst), int C, int h, int w, int oh, int ow) {
  const int c = get_global_id(0), p = get_global_id(1), n = get_global_id(2);
  if (c >= C) return;
  const int y = p / ow, x = p % ow;
  __global const float* s = PTR(src) + (((long)n * h + 2 * y) * w + 2 * x) * C + c;
  const long row = (long)w * C;
  PTR(dst)[((long)n * oh * ow + p) * C + c] = (s[0] + s[C] + s[row] + s[row + C]) / 4.0f;
}

inline float sum16(float16 v) {
  const float8 a = v.lo + v.hi;
  const float4 b = a.lo + a.hi;
  const float2 c = b.lo + b.hi;
  return c.x + c.y;
}

// Σ_c a[c]·b[c], 16 channels at a time.
inline float dot_channels(__global const float* a, __global const float* b, int C) {
  float16 acc = 0.0f;
  int c = 0;
  for (; c + 16 <= C; c += 16) acc += vload16(0, a + c) * vload16(0, b + c);
  float s = sum16(acc);
  for (; c < C; ++c) s += a[c] * b[c];
  return s;
}

// The window's distinct indices along an axis: TAPS + 1, one more when the round trip
// carries a tap across an integer.
#define SPAN (TAPS + 2)

// corr_lookup's result for one level with the correlations of the window computed here:
// scale · f1[p] · f2_level[q] for the (at most SPAN × SPAN) positions q the taps touch.
__kernel void corr_lookup_features(CTENSOR(f1), CTENSOR(f2), CTENSOR(flow), int flow_ns, TENSOR(out), int out_ns,
                                   int H1, int W1, int h, int w, int C, int level, float scale) {
  const int px = get_global_id(0), py = get_global_id(1), n = get_global_id(2);
  if (px >= W1) return;
  const int plane1 = H1 * W1;
  lookup_window t;
  pixel_window(PTR(flow), flow_ns, n, px, py, H1, W1, h, w, level, &t);
  const int xs = t.x0[0], ys = t.y0[0];
  const int nx = min(t.x1[TAPS - 1] - xs + 1, SPAN), ny = min(t.y1[TAPS - 1] - ys + 1, SPAN);
  __global const float* a = PTR(f1) + ((long)n * plane1 + py * W1 + px) * C;
  __global const float* b = PTR(f2) + (long)n * h * w * C;
  float corr[SPAN][SPAN];
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) corr[iy][ix] = dot_channels(a, b + ((long)(ys + iy) * w + xs + ix) * C, C) * scale;
  __global float* o = PTR(out) + n * out_ns + level * TAPS * TAPS * plane1 + py * W1 + px;
  for (int dx = 0; dx < TAPS; ++dx) {
    const int a0 = t.x0[dx] - xs, a1 = t.x1[dx] - xs;
    for (int dy = 0; dy < TAPS; ++dy) {
      const int b0 = t.y0[dy] - ys, b1 = t.y1[dy] - ys;
      o[(dx * TAPS + dy) * plane1] = corr[b0][a0] * (t.wx0[dx] * t.wy0[dy]) + corr[b0][a1] * (t.wx1[dx] * t.wy0[dy]) +
                                     corr[b1][a0] * (t.wx0[dx] * t.wy1[dy]) + corr[b1][a1] * (t.wx1[dx] * t.wy1[dy]);
    }
  }
}

// RAFT-Stereo's lookup of one level: out[level·TAPS + dx + R] = the level's row of (y, x1)
// sampled linearly (zeros outside) at x/2^level + dx, through the same coordinate round
// trip (the row coordinate is exactly 0 on the one-row plane). Work-item (block of 16
// pixels from block_start, y, n), explicitly vectorised: PoCL left the one-pixel form
// scalar.
__kernel void row_lookup(CTENSOR(vol), CTENSOR(flow), int flow_ns, TENSOR(out), int out_ns, int H, int W1, int w,
                         int level) {
  const int py = get_global_id(1), n = get_global_id(2);
  if (16 * (int)get_global_id(0) >= W1) return;
  const int x0 = block_start(get_global_id(0), W1), plane1 = H * W1;
  const int16 col = block_columns(x0, W1) - x0;  // lanes past a row narrower than 16: its last pixel
  const float16 c = (convert_float16(x0 + col) + load16_clamped(PTR(flow) + n * flow_ns + py * W1, x0, W1)) /
                    (float)(1 << level);
  __global const float* v = PTR(vol) + ((long)n * plane1 + py * W1 + x0) * w;
  __global float* o = PTR(out) + n * out_ns + level * TAPS * plane1 + py * W1 + x0;
  for (int d = 0; d < TAPS; ++d)
    store16(row_samples16(v, w, col, c + (float)(d - RADIUS)), o + d * plane1, W1 - x0);
}
