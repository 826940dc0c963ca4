// Convolutions as matrix products over packed panels, the way a CPU GEMM runs them.
//
// A panel holds C input channels × 16 lanes (16 output pixels or tiles) contiguously,
// in one of three layouts (LAYOUT):
//   0, Winograd: v[((frame·blocks + b)·C + c)·16 + lane], the KT taps over frames;
//   1, im2col: v[((b·C + c)·KT + tap)·16 + lane], KT taps of its own;
//   2, row segments, for a kernel of one row (1×KT): v[(b·C + c)·SEG + j], the SEG =
//      16 + KT − 1 inputs of one row that the block's 16 pixels and KT taps read, tap
//      kt at j = kt + lane. KT times fewer values to write and to read than im2col
//      (15 for BiDAStereo's 1×1×15 GRU convs), so a block's panel stays in L1/L2;
//   3, column strips, for a kernel of one column (KT×1): the blocks of STRIP rows and
//      16 columns share v[((s·C + c)·(STRIP + KT − 1) + i)·16 + lane], the STRIP + KT − 1
//      input rows i of strip s; row r's tap kt reads row r + kt.
// Read as one stream per work-item, a panel stays in cache for the next work-item. The
// tensors' own channel planes are H·W apart, often a power of two: a work-item that
// walks C channels of a plane then hits one cache set C times and loses its input
// before its neighbours can reuse it (measured: a 1×1 conv of 324 channels runs 1.5×
// faster at 31×64 than at 32×64).
//
// pack_panels writes the im2col panels, pack_segments the row segments, pack_strips
// the column strips; kernels/conv_winograd.cl's input transform writes the Winograd
// path's.

#ifndef OB
#define OB 6
#endif
#ifndef KT
#define KT 1
#endif
#ifndef KH
#define KH 1
#endif
#ifndef KW
#define KW 1
#endif
#ifndef LAYOUT
#define LAYOUT 0
#endif
#define SEG (16 + KT - 1)
#ifndef STRIP
#define STRIP 16
#endif
#define STRIP_ROWS (STRIP + KT - 1)
#ifndef HAS_RES
#define HAS_RES 0
#endif

DEFINE_ACTIVATE(float16)

// The products, one work-item per (block of OB output channels, block b of 16 lanes,
// item ξ and output frame f): sum(o, lanes) = Σ_c Σ_kt u[ξ](o, c, kt) · v[ξ](c, frame
// f + kt, lanes). OB·16 sums in registers, one 16-lane load and OB broadcast weights
// per (c, kt): the register block of a GEMM micro-kernel (OB follows the device's
// vector width: 6 with AVX2's 16 registers). u is packed [items][O/OB][wc][KT][OB]
// (zeros past O) and the panels hold its channels c0 … c0+C−1; blocks: panels per
// frame; inFrames = outFrames + KT − 1.
// LAYOUT 0 reads the first C channels of panels of vc channels (v a view from the first
// channel read: two layers over different channels of one input share its transformed
// panels, net/ops/conv_winograd.h) and stores the sums at
// m[((ξ·O + o)·outFrames + f)·blocks·16 + 16·b + lane]; LAYOUT 1, 2 and 3 ignore vc.
// LAYOUT 1, 2 and 3 (one item, one frame, taps in the panels) sum into image (n, t)
// of oi: the first chunk of channels adds the bias, later ones what is there, the last
// one the residual and the activation. Block b0 + b holds pixels 16·(b0 + b) + lane
// (< pixels, rows contiguous) in layout 1; columns 16·j + lane (< oi.w) of row i in
// layout 2, b0 + b = i·⌈oi.w/16⌉ + j; and in layout 3 the same columns of row
// STRIP·g + r (< oi.h), b0 + b = (g·⌈oi.w/16⌉ + j)·STRIP + r.
__kernel void panel_products(CTENSOR(v), CTENSOR(u), TENSOR(m), int C, int wc, int c0, int O, int blocks, int vc,
                             int inFrames, int outFrames, CTENSOR(bias), CTENSOR(res), int res_ns, conv_images oi,
                             int n, int t, int b0, int first, int last) {
  const int ob = get_global_id(0), b = get_global_id(1), z = get_global_id(2);
  const int f = z % outFrames, xi = z / outFrames, nob = (O + OB - 1) / OB;
#if LAYOUT == 1
  const __global float* vp = PTR(v) + b * C * KT * 16;
#define PANEL_AT(c, kt) (vp + ((c) * KT + (kt)) * 16)
#elif LAYOUT == 2
  const __global float* vp = PTR(v) + b * C * SEG;
#define PANEL_AT(c, kt) (vp + (c) * SEG + (kt))
#elif LAYOUT == 3
  const __global float* vp = PTR(v) + ((b / STRIP) * C * STRIP_ROWS + b % STRIP) * 16;
#define PANEL_AT(c, kt) (vp + ((c) * STRIP_ROWS + (kt)) * 16)
#else
  const int panel = vc * 16, frame = blocks * panel;
  const __global float* vp = PTR(v) + (xi * inFrames + f) * frame + b * panel;
#define PANEL_AT(c, kt) (vp + (kt) * frame + (c) * 16)
#endif
  const __global float* wp = PTR(u) + ((xi * nob + ob) * wc + c0) * KT * OB;
  float16 acc[OB];
#pragma unroll
  for (int o = 0; o < OB; ++o) acc[o] = (float16)(0.0f);
  for (int c = 0; c < C; ++c) {
    // Taps in the panels one at a time: unrolled, PoCL's schedule of the 15 taps of a
    // 1×15 kernel spilled accumulators (20 stack moves per channel, 46 beside GELU's
    // epilogue), and one at a time ran its passes in 30 ms instead of 35–60.
#if LAYOUT
#pragma unroll 1
#else
#pragma unroll
#endif
    for (int kt = 0; kt < KT; ++kt) {
      const float16 x = vload16(0, PANEL_AT(c, kt));
      const __global float* wk = wp + (c * KT + kt) * OB;
#pragma unroll
      for (int o = 0; o < OB; ++o) acc[o] = fma((float16)(wk[o]), x, acc[o]);
    }
  }
#if LAYOUT
#if LAYOUT == 1
  const int p = 16 * (b0 + b), count = min(16, oi.h * oi.w - p);
#elif LAYOUT == 2
  const int rowBlocks = (oi.w + 15) / 16, x0 = 16 * ((b0 + b) % rowBlocks);
  const int p = (b0 + b) / rowBlocks * oi.w + x0, count = min(16, oi.w - x0);
#else
  const int rowBlocks = (oi.w + 15) / 16, strip = (b0 + b) / STRIP, x0 = 16 * (strip % rowBlocks);
  const int y = strip / rowBlocks * STRIP + (b0 + b) % STRIP;
  const int p = y * oi.w + x0, count = y < oi.h ? min(16, oi.w - x0) : 0;
#endif
#pragma unroll
  for (int o = 0; o < OB; ++o) {
    const int oc = ob * OB + o;
    if (oc >= O) break;
    const int at = oc * oi.cs + t * oi.ts + p;
    __global float* op = PTR(m) + n * oi.ns + at;
    if (count == 16) {
      float16 s = acc[o] + (first ? (float16)(PTR(bias)[oc]) : vload16(0, op));
#if HAS_RES
      if (last) s += vload16(0, PTR(res) + n * res_ns + at);
#endif
      if (last) s = activate_float16(s);
      vstore16(s, 0, op);
      continue;
    }
    lanes16 l;
    l.v = acc[o];
    for (int i = 0; i < count; ++i) {
      float s = l.s[i] + (first ? PTR(bias)[oc] : op[i]);
#if HAS_RES
      if (last) s += PTR(res)[n * res_ns + at + i];
#endif
      op[i] = last ? activate(s) : s;
    }
  }
#else
  __global float* mp = PTR(m) + ((xi * O + ob * OB) * outFrames + f) * blocks * 16 + b * 16;
#pragma unroll
  for (int o = 0; o < OB; ++o)
    if (ob * OB + o < O) vstore16(acc[o], 0, mp + o * outFrames * blocks * 16);
#endif
}

// im2col into panels: one work-item per (input channel c0 + c, PACK_BLOCKS blocks of
// 16 output pixels 16·(b0 + b) + lane of image (n, t) of oi; PoCL spends more on a
// work-item than on copying one block): for each tap (ky, kx) the inputs at
// (SH·y + ky − ph, SW·x + kx − pw), zeros outside, SH and SW (1 or 2) the strides. A
// block inside one row loads each input row it needs once, directly or through a
// staged segment with its zeros where it meets the padding.
#ifndef SH
#define SH 1
#endif
#ifndef SW
#define SW 1
#endif
#define ROW_SEG (16 + KW - 1)
// The SW·15 + KW inputs of one row that a block's taps read, and room for the last
// tap's second vector at stride 2.
#define STRIDED_SEG (SW * 16 + KW - 1)
#ifndef PACK_BLOCKS
#define PACK_BLOCKS 8
#endif
// Lanes 0 … 15 of tap kx from a row segment s: s[kx + SW·lane].
#if SW == 1
#define TAP16(s, kx) vload16(0, (s) + (kx))
#else
#define TAP16(s, kx)                                                                           \
  shuffle2(vload16(0, (s) + (kx)), vload16(0, (s) + (kx) + 16),                                \
           (uint16)(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30))
#endif
// Input (y, x) of the channel plane xc, zero outside it (the padding).
inline float input_at(const __global float* xc, conv_images xi, int y, int x) {
  return y >= 0 && y < xi.h && x >= 0 && x < xi.w ? xc[y * xi.w + x] : 0.0f;
}

inline void pack_block(const __global float* xc, conv_images xi, conv_images oi, conv_geometry g,
                       __global float* dst, int p) {
  const int y = p / oi.w, x = p % oi.w, xs = SW * x - g.pw;
#pragma unroll
  for (int ky = 0; ky < KH; ++ky) {
    const int yi = SH * y + ky - g.ph;
    __global float* out = dst + ky * KW * 16;
    if (x + 16 <= oi.w) {
      if (yi >= 0 && yi < xi.h && xs >= 0 && xs + STRIDED_SEG <= xi.w) {
#pragma unroll
        for (int kx = 0; kx < KW; ++kx) vstore16(TAP16(xc + yi * xi.w + xs, kx), 0, out + kx * 16);
        continue;
      }
      float seg[STRIDED_SEG];
      for (int i = 0; i < STRIDED_SEG; ++i) seg[i] = input_at(xc, xi, yi, xs + i);
#pragma unroll
      for (int kx = 0; kx < KW; ++kx) vstore16(TAP16(seg, kx), 0, out + kx * 16);
      continue;
    }
#pragma unroll
    for (int kx = 0; kx < KW; ++kx) {
      lanes16 l;
      for (int i = 0; i < 16; ++i) {
        const int q = p + i, yq = SH * (q / oi.w) + ky - g.ph, xq = SW * (q % oi.w) + kx - g.pw;
        l.s[i] = q < oi.h * oi.w ? input_at(xc, xi, yq, xq) : 0.0f;
      }
      vstore16(l.v, 0, out + kx * 16);
    }
  }
}

__kernel void pack_panels(CTENSOR(x), conv_images xi, conv_images oi, conv_geometry g, TENSOR(v), int c0, int C,
                          int n, int t, int b0, int blocks) {
  const int c = get_global_id(0), first = get_global_id(1) * PACK_BLOCKS;
  const __global float* xc = PTR(x) + n * xi.ns + (c0 + c) * xi.cs + t * xi.ts;
  for (int b = first; b < min(blocks, first + PACK_BLOCKS); ++b)
    pack_block(xc, xi, oi, g, PTR(v) + (b * C + c) * KH * KW * 16, 16 * (b0 + b));
}

// Row segments (LAYOUT 2 of panel_products, a kernel of one row: KH = 1, KT = KW taps),
// work-items as pack_panels': block b0 + b, row i and columns 16·j …, gets the input
// row i − ph from column 16·j − pw on, ROW_SEG values, zeros outside.
__kernel void pack_segments(CTENSOR(x), conv_images xi, conv_images oi, conv_geometry g, TENSOR(v), int c0, int C,
                            int n, int t, int b0, int blocks) {
  const int c = get_global_id(0), first = get_global_id(1) * PACK_BLOCKS, rowBlocks = (oi.w + 15) / 16;
  const __global float* xc = PTR(x) + n * xi.ns + (c0 + c) * xi.cs + t * xi.ts;
  for (int b = first; b < min(blocks, first + PACK_BLOCKS); ++b) {
    const int yi = (b0 + b) / rowBlocks - g.ph, xs = 16 * ((b0 + b) % rowBlocks) - g.pw;
    __global float* out = PTR(v) + (b * C + c) * ROW_SEG;
    if (yi >= 0 && yi < xi.h && xs >= 0 && xs + ROW_SEG <= xi.w) {
      const __global float* row = xc + yi * xi.w;
      vstore16(vload16(0, row + xs), 0, out);
      for (int i = 16; i < ROW_SEG; ++i) out[i] = row[xs + i];
    } else {
      for (int i = 0; i < ROW_SEG; ++i) out[i] = input_at(xc, xi, yi, xs + i);
    }
  }
}

// Column strips (LAYOUT 3 of panel_products, a kernel of one column: KW = 1, KT = KH
// taps): one work-item per (input channel c0 + c, strip b0/STRIP + s), the STRIP + KH − 1
// input rows from STRIP·g − ph on, columns 16·j − pw …, zeros outside.
__kernel void pack_strips(CTENSOR(x), conv_images xi, conv_images oi, conv_geometry g, TENSOR(v), int c0, int C,
                          int n, int t, int b0, int blocks) {
  const int c = get_global_id(0), s = get_global_id(1), rowBlocks = (oi.w + 15) / 16;
  const int strip = b0 / STRIP + s, y0 = strip / rowBlocks * STRIP - g.ph, xs = 16 * (strip % rowBlocks) - g.pw;
  const __global float* xc = PTR(x) + n * xi.ns + (c0 + c) * xi.cs + t * xi.ts;
  __global float* out = PTR(v) + (s * C + c) * (STRIP + KH - 1) * 16;
  for (int i = 0; i < STRIP + KH - 1; ++i, out += 16) {
    const int yi = y0 + i;
    if (yi >= 0 && yi < xi.h && xs >= 0 && xs + 16 <= xi.w) {
      vstore16(vload16(0, xc + yi * xi.w + xs), 0, out);
      continue;
    }
    for (int l = 0; l < 16; ++l) out[l] = input_at(xc, xi, yi, xs + l);
  }
}
