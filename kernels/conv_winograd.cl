// The input and output transforms of the Winograd convolution F(4×4, 3×3) (Lavin and
// Gray, "Fast Algorithms for Convolutional Neural Networks", 2016), interpolation
// points 0, ±1, ±2 and ∞. A 3×3 stride-1 convolution of a 6×6 input patch d to its
// 4×4 outputs is Y = Aᵀ[(G g Gᵀ) ⊙ (Bᵀ d B)]A: 36 multiplications instead of 144. Summed
// over input channels, the 36 element-wise products become 36 independent matrix
// products over (output channel × input channel): panel_products of
// kernels/conv_panels.cl, whose panels the input transform writes; or, where a block's
// transformed input fits local memory, all three for one block in one work-item
// (winograd_fused, at the end). The host transforms the weights (G g Gᵀ) once, at load
// (net/ops/conv_winograd.cpp).
//
// A 3×3×KT kernel (KT > 1) sums KT such 2-D convolutions of neighbouring frames, so
// its products are KT-tap convolutions over the frames of the transformed values.
//
// Tiles: each output image (frame) of oi is cut into 4×4 tiles, th = ⌈oi.h/4⌉ rows of
// tw = ⌈oi.w/4⌉, and each row into nblk = ⌈tw/16⌉ blocks of 16 tiles (the vector lanes
// of every stage; lanes past the row's end carry values nobody reads). A launch handles
// a chunk of item n: frames f0 … f0+nf−1 (input frames for the input transform, zeros
// outside the input; output frames for the output one) and in each of them the tile
// rows ty0 … ty0+nty−1. Its row r is frame f0 + r / nty, tile row ty0 + r % nty, of
// nrows = nf·nty rows. For the 36 positions ξ of the 6×6 transform,
//   v[(((ξ·nrows + r)·nblk + blk)·C + c)·16 + lane]  (a block's channels contiguous:
//     the products read each block's C×16 panel as one stream), and
//   m[((ξ·O + o)·nrows + r)·nblk·16 + blk·16 + lane]  (a row's tiles contiguous, for
//     the output transform's loads).

// Bᵀ·u for one column (or row) u of six values.
#define B_T(u, r)                                   \
  do {                                              \
    r[0] = 4.0f * u[0] - 5.0f * u[2] + u[4];        \
    r[1] = -4.0f * (u[1] + u[2]) + u[3] + u[4];     \
    r[2] = 4.0f * (u[1] - u[2]) - u[3] + u[4];      \
    r[3] = 2.0f * (u[3] - u[1]) - u[2] + u[4];      \
    r[4] = 2.0f * (u[1] - u[3]) - u[2] + u[4];      \
    r[5] = 4.0f * u[1] - 5.0f * u[3] + u[5];        \
  } while (0)

// Aᵀ·u for one column (or row) u of six values: four outputs.
#define A_T(u, r)                                       \
  do {                                                  \
    r[0] = u[0] + u[1] + u[2] + u[3] + u[4];            \
    r[1] = (u[1] - u[2]) + 2.0f * (u[3] - u[4]);        \
    r[2] = (u[1] + u[2]) + 4.0f * (u[3] + u[4]);        \
    r[3] = (u[1] - u[2]) + 8.0f * (u[3] - u[4]) + u[5]; \
  } while (0)

#ifndef SEGW
#define SEGW 144
#endif

// 4×4 transposes within each 128-bit half of r[0…3]: lane q of half h of o[k] is lane k
// of half h of r[q]. Shuffles within 128 bits only (AVX2 pays extra for crossing them).
inline void transpose4x4(const float8 r[4], float8 o[4]) {
  const float8 t0 = shuffle2(r[0], r[1], (uint8)(0, 8, 1, 9, 4, 12, 5, 13));
  const float8 t1 = shuffle2(r[0], r[1], (uint8)(2, 10, 3, 11, 6, 14, 7, 15));
  const float8 t2 = shuffle2(r[2], r[3], (uint8)(0, 8, 1, 9, 4, 12, 5, 13));
  const float8 t3 = shuffle2(r[2], r[3], (uint8)(2, 10, 3, 11, 6, 14, 7, 15));
  o[0] = shuffle2(t0, t2, (uint8)(0, 1, 8, 9, 4, 5, 12, 13));
  o[1] = shuffle2(t0, t2, (uint8)(2, 3, 10, 11, 6, 7, 14, 15));
  o[2] = shuffle2(t1, t3, (uint8)(0, 1, 8, 9, 4, 5, 12, 13));
  o[3] = shuffle2(t1, t3, (uint8)(2, 3, 10, 11, 6, 7, 14, 15));
}

// Column k (k = 0 … 5) of each of the 16 tiles that start at s, s + 4, …, s + 60. A
// block's lanes hold its tiles in the order the transposes leave them,
//   lane:  0 1 2 3  4 5 6 7  8  9 10 11   12 13 14 15
//   tile:  0 2 4 6  1 3 5 7  8 10 12 14    9 11 13 15,
// which the products ignore and the output transform's transposes undo. Columns 4
// and 5 are columns 0 and 1 of the next tile: the same transposes of loads 4 later.
// s[0 … 67] are read; tile_columns reads a private row, tile_columns_global a global one.
#define DEFINE_TILE_COLUMNS(NAME, SPACE)                                                                \
  inline void NAME(SPACE const float* s, float16 c[6]) {                                                \
    float8 lo[4], hi[4], o[4], p[4];                                                                    \
    _Pragma("unroll") for (int h = 0; h < 2; ++h) {                                                     \
      _Pragma("unroll") for (int q = 0; q < 4; ++q) {                                                   \
        lo[q] = vload8(0, s + 32 * h + 8 * q);                                                          \
        hi[q] = vload8(0, s + 32 * h + 8 * q + 4);                                                      \
      }                                                                                                 \
      transpose4x4(lo, o);                                                                              \
      transpose4x4(hi, p);                                                                              \
      if (h == 0) {                                                                                     \
        c[0].lo = o[0], c[1].lo = o[1], c[2].lo = o[2], c[3].lo = o[3], c[4].lo = p[0], c[5].lo = p[1]; \
      } else {                                                                                          \
        c[0].hi = o[0], c[1].hi = o[1], c[2].hi = o[2], c[3].hi = o[3], c[4].hi = p[0], c[5].hi = p[1]; \
      }                                                                                                 \
    }                                                                                                   \
  }
DEFINE_TILE_COLUMNS(tile_columns, __private)
DEFINE_TILE_COLUMNS(tile_columns_global, __global)

// Input row y into seg, column j of seg being input column j − pw, zeros outside the
// input (SEGW, a build option, covers every block's columns).
inline void stage_row(float seg[SEGW], const __global float* xc, int y, conv_images xi, int pw) {
#pragma unroll
  for (int j = 0; j < SEGW; j += 16) vstore16((float16)(0.0f), 0, seg + j);
  if (y < 0 || y >= xi.h) return;
  const __global float* row = xc + y * xi.w;
  if (xi.w < 16) {
    for (int j = 0; j < xi.w; ++j) seg[pw + j] = row[j];
    return;
  }
  for (int j = 0; j < xi.w; j += 16) {
    const int j0 = min(j, xi.w - 16);
    vstore16(vload16(0, row + j0), 0, seg + pw + j0);
  }
}

// The 36 values Bᵀ·d·B of 16 tiles, position ξ = 6·i + k at w[ξ]; d[i][k] is row i,
// column k of the tiles.
inline void transform_input(const float16 d[6][6], float16 w[36]) {
  float16 bd[6][6];  // Bᵀ·d, column by column
#pragma unroll
  for (int k = 0; k < 6; ++k) {
    float16 u[6], r[6];
#pragma unroll
    for (int i = 0; i < 6; ++i) u[i] = d[i][k];
    B_T(u, r);
#pragma unroll
    for (int i = 0; i < 6; ++i) bd[i][k] = r[i];
  }
#pragma unroll
  for (int i = 0; i < 6; ++i) B_T(bd[i], (w + 6 * i));  // (Bᵀ·d)·B, row by row
}

// The cache lines of columns x0 … x0+cols−1 of rows y0 … y0+5 of the plane xc (clamped
// to the plane), for the next channel while this one is transformed: the rows one
// work-item reads from a plane are too short for the hardware to see a stream, and
// waiting on each miss cost up to a seventh of a layer's time (48→48 channels at
// 256×512 on Zen 2, fused: 18.7 → 16.3 ms; 384→128 at 64×128, the input transform:
// 5.9–5.1 → 5.0–4.2 ms). PREFETCH: the plan's (clang's builtin).
#ifdef PREFETCH
inline void prefetch_rows(const __global float* xc, conv_images xi, int y0, int x0, int cols) {
  const int x = clamp(x0, 0, xi.w - 1);
#pragma unroll
  for (int i = 0; i < 6; ++i) {
    const __global float* row = xc + clamp(y0 + i, 0, xi.h - 1) * xi.w;
    for (int j = 0; j < cols; j += 16) __builtin_prefetch(row + min(x + j, xi.w - 1));
  }
}
#endif

// One work-item per (row of tiles, input channel): the row's six input rows staged
// with their zero padding, then 16 tiles at a time as vector lanes. Rows of tiles are
// the fastest index, so consecutive work-items read on down one channel plane (two of
// their six rows were the previous one's): 15 % less time than channels first on the
// 64-channel layers at 256×512.
__kernel void winograd_input(CTENSOR(x), conv_images xi, conv_images oi, conv_geometry g, TENSOR(v), int n, int f0,
                             int ty0, int nty, int nrows) {
  const int r = get_global_id(0), c = get_global_id(1);
  if (r >= nrows) return;
  const int tw = (oi.w + 3) / 4, t = f0 + r / nty, ty = ty0 + r % nty;
  const bool frameIn = t >= 0 && t < xi.t;
  const __global float* xc = PTR(x) + n * xi.ns + c * xi.cs + (frameIn ? t : 0) * xi.ts;
  float seg[6][SEGW];
#pragma unroll
  for (int i = 0; i < 6; ++i) stage_row(seg[i], xc, frameIn ? ty * 4 - g.ph + i : -1, xi, g.pw);
#ifdef PREFETCH
  if (frameIn && c + 1 < xi.c) prefetch_rows(xc + xi.cs, xi, ty * 4 - g.ph, 0, xi.w);
#endif
  const int nblk = (tw + 15) / 16, panel = xi.c * 16, xiStride = nrows * nblk * panel;
  __global float* vr = PTR(v) + r * nblk * panel + c * 16;
  for (int b = 0; b < tw; b += 16) {
    float16 d[6][6], w[36];
#pragma unroll
    for (int i = 0; i < 6; ++i) tile_columns(seg[i] + 4 * b, d[i]);
    transform_input(d, w);
#pragma unroll
    for (int q = 0; q < 36; ++q) vstore16(w[q], 0, vr + q * xiStride + (b / 16) * panel);
  }
}

DEFINE_ACTIVATE(float16)

// Column j (j = 0 … 3) of the outputs of a block's 16 tiles, in tile_columns' lane
// order, as the 64 consecutive values of their row: the same transposes undo it.
inline void tile_row(const float16 y[4], float16 out[4]) {
  float8 a[4], b[4], ra[4], rb[4];
#pragma unroll
  for (int j = 0; j < 4; ++j) a[j] = y[j].lo, b[j] = y[j].hi;
  transpose4x4(a, ra);
  transpose4x4(b, rb);
  out[0] = (float16)(ra[0], ra[1]);
  out[1] = (float16)(ra[2], ra[3]);
  out[2] = (float16)(rb[0], rb[1]);
  out[3] = (float16)(rb[2], rb[3]);
}

// The 4×4 outputs of a block's 16 tiles from their 36 sums mv (position ξ = 6·i + k):
// tile row ty, columns x0 … x0+63 of the plane op, with the bias b, the residual rp
// (HAS_RES) and the activation (conv_direct's epilogue). Columns past the output's last
// are not written.
inline void store_tiles(const float16 mv[36], conv_images oi, int ty, int x0, float b, __global float* op,
                        const __global float* rp) {
  float16 am[4][6];  // Aᵀ·m, column by column
#pragma unroll
  for (int k = 0; k < 6; ++k) {
    float16 u[6], w[4];
#pragma unroll
    for (int i = 0; i < 6; ++i) u[i] = mv[i * 6 + k];
    A_T(u, w);
#pragma unroll
    for (int i = 0; i < 4; ++i) am[i][k] = w[i];
  }
  const int full = x0 + 64 <= oi.w;
#pragma unroll
  for (int i = 0; i < 4; ++i) {
    const int y = ty * 4 + i;
    if (y >= oi.h) break;
    float16 cols[4], row[4];
    A_T(am[i], cols);
    tile_row(cols, row);
    const int at = y * oi.w + x0;
#pragma unroll
    for (int s = 0; s < 4; ++s) {
      float16 val = row[s] + b;
      if (full) {
#if HAS_RES
        val += vload16(0, rp + at + 16 * s);
#endif
        vstore16(activate_float16(val), 0, op + at + 16 * s);
      } else {
        lanes16 l;
        l.v = val;
        for (int e = 0; e < 16 && x0 + 16 * s + e < oi.w; ++e) {
          float v = l.s[e];
#if HAS_RES
          v += rp[at + 16 * s + e];
#endif
          op[at + 16 * s + e] = activate(v);
        }
      }
    }
  }
}

// One work-item per (row of tiles, output channel), 16 tiles at a time as vector
// lanes: the 36 products summed over input channels back to the tiles' 4×4 outputs.
__kernel void winograd_output(CTENSOR(m), conv_images oi, CTENSOR(bias), TENSOR(out), CTENSOR(res), int res_ns,
                              int n, int f0, int ty0, int nty, int nrows) {
  const int r = get_global_id(0), o = get_global_id(1);
  if (r >= nrows) return;
  const int tw = (oi.w + 3) / 4, t = f0 + r / nty, ty = ty0 + r % nty;
  const int nblk = (tw + 15) / 16, pc = nrows * nblk * 16, xiStride = oi.c * pc;
  const __global float* mr = PTR(m) + o * pc + r * nblk * 16;
  const int plane = o * oi.cs + t * oi.ts;
  for (int blk = 0; blk < tw; blk += 16) {
    float16 mv[36];
#pragma unroll
    for (int q = 0; q < 36; ++q) mv[q] = vload16(0, mr + q * xiStride + blk);
    store_tiles(mv, oi, ty, blk * 4, PTR(bias)[o], PTR(out) + n * oi.ns + plane,
                PTR(res) + n * res_ns + plane);
  }
}

#ifdef CIN
// The 68 input columns xs … that one block's 16 tiles read.
#define BLOCK_SEG 68
// Columns xs … xs+67 of row y of the plane xc into seg, zeros outside the input.
inline void stage_block_row(float seg[BLOCK_SEG], const __global float* xc, int y, conv_images xi, int xs) {
  const bool rowIn = y >= 0 && y < xi.h;
  const __global float* row = xc + (rowIn ? y : 0) * xi.w;
  for (int j = 0; j < BLOCK_SEG; ++j) seg[j] = rowIn && xs + j >= 0 && xs + j < xi.w ? row[xs + j] : 0.0f;
}

// Rows ty·4 − ph … + 5 of the block of 16 tiles whose first input column is xs, as
// tile_columns gives them. A block inside the input's columns reads its rows where they
// are (48→48 channels at 256×512: 5–8 % less time than staging them); one that meets
// the padding stages them with their zeros.
inline void block_rows(const __global float* xc, conv_images xi, int y0, int xs, float16 d[6][6]) {
  if (xs >= 0 && xs + BLOCK_SEG <= xi.w) {
#pragma unroll
    for (int i = 0; i < 6; ++i) {
      if (y0 + i >= 0 && y0 + i < xi.h) {
        tile_columns_global(xc + (y0 + i) * xi.w + xs, d[i]);
      } else {
#pragma unroll
        for (int k = 0; k < 6; ++k) d[i][k] = (float16)(0.0f);
      }
    }
    return;
  }
  float seg[6][BLOCK_SEG];
#pragma unroll
  for (int i = 0; i < 6; ++i) stage_block_row(seg[i], xc, y0 + i, xi, xs);
#pragma unroll
  for (int i = 0; i < 6; ++i) tile_columns(seg[i], d[i]);
}

// The whole convolution of one block of 16 tiles in one work-item, for layers of CIN
// input channels and one frame tap: the block's transformed input (36·CIN vectors) is
// made in local memory, then the products of each OB output channels are summed
// straight into its outputs. Nothing passes through global scratch, and one work-item
// does the work of 36·⌈O/OB⌉ product work-items.
// One work-item per (block, row of tiles, item·frame); u as panel_products reads it.
__kernel void winograd_fused(CTENSOR(x), conv_images xi, conv_images oi, conv_geometry g, CTENSOR(u),
                             CTENSOR(bias), TENSOR(out), CTENSOR(res), int res_ns) {
  const int blk = get_global_id(0), ty = get_global_id(1), z = get_global_id(2);
  const int n = z / oi.t, t = z % oi.t, x0 = 64 * blk;
  __local float16 V[36 * CIN];
  for (int c = 0; c < CIN; ++c) {
    const __global float* xc = PTR(x) + n * xi.ns + c * xi.cs + t * xi.ts;
#ifdef PREFETCH
    if (c + 1 < CIN) prefetch_rows(xc + xi.cs, xi, ty * 4 - g.ph, x0 - g.pw, BLOCK_SEG);
#endif
    float16 d[6][6], w[36];
    block_rows(xc, xi, ty * 4 - g.ph, x0 - g.pw, d);
    transform_input(d, w);
#pragma unroll
    for (int q = 0; q < 36; ++q) V[q * CIN + c] = w[q];
  }
  const int nob = (oi.c + OB - 1) / OB;
  for (int ob = 0; ob < nob; ++ob) {
    float16 mv[OB][36];
    for (int q = 0; q < 36; ++q) {
      const __global float* wp = PTR(u) + (q * nob + ob) * CIN * OB;
      float16 acc[OB];
#pragma unroll
      for (int o = 0; o < OB; ++o) acc[o] = (float16)(0.0f);
      for (int c = 0; c < CIN; ++c) {
        const float16 v = V[q * CIN + c];
#pragma unroll
        for (int o = 0; o < OB; ++o) acc[o] = fma((float16)(wp[c * OB + o]), v, acc[o]);
      }
#pragma unroll
      for (int o = 0; o < OB; ++o) mv[o][q] = acc[o];
    }
    for (int o = 0; o < OB && ob * OB + o < oi.c; ++o) {
      const int oc = ob * OB + o, plane = oc * oi.cs + t * oi.ts;
      store_tiles(mv[o], oi, ty, x0, PTR(bias)[oc], PTR(out) + n * oi.ns + plane, PTR(res) + n * res_ns + plane);
    }
  }
}
#endif
