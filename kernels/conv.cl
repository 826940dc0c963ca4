// Direct convolutions, register-blocked: one work-item computes VW consecutive output
// pixels of a row (one explicit vector) × RB output rows × OB output channels, so each
// loaded input vector feeds OB·(rows it touches) FMAs and each weight feeds RB·VW.
// All blocking parameters and the kernel size are build options so that every loop
// below unrolls and folds (a CPU wants VW=16; a GPU VW=1 and a larger work-group).
//
// Geometry (common.cl's conv_images and conv_geometry, set by the host, which folds 2-D
// and 3-D convs onto them): input image (n, t) of an N,C,T,H,W tensor starts at
// n·in_ns + t·in_ts, channel c adds c·in_cs, rows are W apart. The kernel size and
// strides are build options here; the geometry's copies of them go unread. KT > 1
// convolves over t as well (3×3×3, frame stride ST); the host maps other 3-D kernels
// onto 2-D ones over suitable images.
//
// Weights are packed by the host as [O/OB][C][KT][KH][KW][OB] (zero-padded in O), the
// bias as [O/OB·OB]. DEPTHWISE: output channel o reads input channel o only (OB = 1).
// HAS_RES: out = act(conv + bias + res), res shaped like out (its own batch stride).
// OB_FAST: dimension 0 of the grid runs over output channel blocks (work-items that
// follow each other read the same input), else over pixel blocks. PREFETCH: prefetch
// that many floats past each row segment read (clang's __builtin_prefetch).

#ifndef VW
#define VW 16
#endif
#ifndef OB
#define OB 16
#endif
#ifndef RB
#define RB 1
#endif
#ifndef KT
#define KT 1
#endif
#ifndef KH
#define KH 3
#endif
#ifndef KW
#define KW 3
#endif
#ifndef ST
#define ST 1
#endif
#ifndef SH
#define SH 1
#endif
#ifndef SW
#define SW 1
#endif
#ifndef DEPTHWISE
#define DEPTHWISE 0
#endif
#ifndef HAS_RES
#define HAS_RES 0
#endif
#ifndef OB_FAST
#define OB_FAST 1
#endif

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#if VW == 1
typedef float vec;
#define VLOAD(p) (*(p))
#define VSTORE(v, p) (*(p) = (v))
#else
typedef CAT(float, VW) vec;
#define VLOAD(p) CAT(vload, VW)(0, p)
#define VSTORE(v, p) CAT(vstore, VW)(v, 0, p)
#endif

typedef union {
  vec v;
  float s[VW];
} lanes;

// Inputs at columns x, x+SW, …, x+(VW−1)·SW of a row, all of them inside it. Stride 2
// takes the even lanes of one load and the odd lanes of one that starts VW−1 later,
// so no column past the last one used is touched. A macro, to read rows in global
// memory and staged segments in private memory alike.
#if SW == 1 || VW == 1
#define LOAD_INSIDE(row, x) VLOAD((row) + (x))
#else
#define LOAD_INSIDE(row, x) ((vec)(VLOAD((row) + (x)).even, VLOAD((row) + (x) + VW - 1).odd))
#endif

// The columns one work-item reads from a row: its VW (strided) pixels and KW taps.
#define SEG ((VW - 1) * SW + KW)

// Copies columns x .. x+SEG−1 of a row into seg, zeros outside [0, W): the edge
// blocks then load from seg exactly as interior ones load from the row. The part
// inside is copied in whole vectors when it is at least one vector long.
__attribute__((always_inline)) inline void stage_segment(float seg[SEG], const __global float* row, int x, int W) {
#if VW > 1 && SEG >= VW
  const int lo = max(x, 0), hi = min(x + SEG, W);
  if (hi - lo >= VW) {
#pragma unroll
    for (int i = 0; i < SEG; i += VW) VSTORE((vec)(0.0f), seg + min(i, SEG - VW));
#pragma unroll 1
    for (int c0 = lo; c0 < hi; c0 += VW) {
      const int s0 = min(c0, hi - VW);
      VSTORE(VLOAD(row + s0), seg + (s0 - x));
    }
    return;
  }
#endif
#pragma unroll
  for (int i = 0; i < SEG; ++i) {
    const int xi = x + i;
    const float v = row[clamp(xi, 0, W - 1)];
    seg[i] = xi >= 0 && xi < W ? v : 0.0f;
  }
}

DEFINE_ACTIVATE(vec)

#if SW > 2 && VW > 1
#error "conv_direct vectorises strides 1 and 2 only"
#endif

// Input channels summed per output channel.
#if DEPTHWISE
#define CIN 1
#else
#define CIN C
#endif
#define ROWS_IN ((RB - 1) * SH + KH)

// acc[j][o] += v · w[o][ky][kx] for every output row j that input row r reaches
// (ky = r − j·SH inside the kernel).
__attribute__((always_inline)) inline void add_tap(vec acc[RB][OB], vec v, const __global float* wk, int r, int kx) {
#pragma unroll
  for (int j = 0; j < RB; ++j) {
    const int ky = r - j * SH;
    if (ky < 0 || ky >= KH) continue;
#pragma unroll
    for (int o = 0; o < OB; ++o) acc[j][o] = fma(v, (vec)(wk[(ky * KW + kx) * OB + o]), acc[j][o]);
  }
}

// Every tap of one frame of the block, column by column: the KH weights of a column
// serve every row, so a compiler that keeps broadcast weights in registers needs only
// KH of them at a time. ROW(r) is input row r of the block (global or private memory),
// X its first column, KEEP(r, v) the loaded vector as it enters the sums, UNROLL the
// loop pragma.
#define ALL_TAPS(ROW, X, KEEP, UNROLL)                                         \
  _Pragma(UNROLL) for (int kx = 0; kx < KW; ++kx) {                            \
    _Pragma(UNROLL) for (int r = 0; r < ROWS_IN; ++r)                          \
      add_tap(SUMS, KEEP(r, LOAD_INSIDE(ROW(r), (X) + kx)), wk, r, kx);         \
  }
#define AS_IS(r, v) (v)

// How a block meets the zero padding: not at all; only with rows (or frames) outside
// the input; or with columns outside it too.
#define INTERIOR 0
#define ROWS_OUT 1
#define COLUMNS_OUT 2

// Adds one work-item's sums to acc. INTERIOR reads the input directly. ROWS_OUT reads
// the nearest row inside instead of each row outside and zeroes what it loaded (no
// branches, vector loads). COLUMNS_OUT stages each row's segment with its zeros
// (rows outside all zero) and reads from there, in loops rather than unrolled: it is
// the rarest case and unrolling it would add a third of the build time. Frames
// outside are skipped.
// SUM_BLOCKS: the taps of each input channel are summed apart and then added to acc
// (two-level summation): 3×3×3 convs over many channels (IGEV's hourglass, ~1300 terms)
// then round like a blocked GEMM rather than one long running sum.
#ifndef SUM_BLOCKS
#define SUM_BLOCKS 0
#endif
#if SUM_BLOCKS
#define SUMS part
#else
#define SUMS acc
#endif
__attribute__((always_inline)) inline void accumulate(vec acc[RB][OB], const __global float* xn,
                                                      const __global float* wp, int cin, int in_cs, int in_ts,
                                                      int t, int T, int pt, int xi0, int yi0, int H, int W,
                                                      const int edge) {
  for (int c = 0; c < cin; ++c) {
#if SUM_BLOCKS
    vec part[RB][OB];
#pragma unroll
    for (int j = 0; j < RB; ++j)
#pragma unroll
      for (int o = 0; o < OB; ++o) part[j][o] = (vec)(0.0f);
#endif
#pragma unroll
    for (int kt = 0; kt < KT; ++kt) {
      const int ti = t * ST + kt - pt;
      if (edge != INTERIOR && (ti < 0 || ti >= T)) continue;
      const __global float* xt = xn + c * in_cs + ti * in_ts;
      const __global float* wk = wp + (c * KT + kt) * (KH * KW * OB);
      if (edge == COLUMNS_OUT) {
        float seg[ROWS_IN][SEG];
#pragma unroll 1
        for (int r = 0; r < ROWS_IN; ++r) {
          const int yi = yi0 + r;
          if (yi >= 0 && yi < H) {
            stage_segment(seg[r], xt + yi * W, xi0, W);
          } else {
#pragma unroll
            for (int i = 0; i < SEG; ++i) seg[r][i] = 0.0f;
          }
        }
#define STAGED_ROW(r) (seg[r])
        ALL_TAPS(STAGED_ROW, 0, AS_IS, "unroll 1")
#undef STAGED_ROW
        continue;
      }
#ifdef PREFETCH
#pragma unroll
      for (int r = 0; r < ROWS_IN; ++r) __builtin_prefetch(xt + (yi0 + r) * W + xi0 + PREFETCH);
#endif
      if (edge == ROWS_OUT) {
#define CLAMPED_ROW(r) (xt + clamp(yi0 + (r), 0, H - 1) * W)
#define ZERO_OUTSIDE(r, v) (yi0 + (r) >= 0 && yi0 + (r) < H ? (v) : (vec)(0.0f))
        ALL_TAPS(CLAMPED_ROW, xi0, ZERO_OUTSIDE, "unroll")
#undef CLAMPED_ROW
#undef ZERO_OUTSIDE
        continue;
      }
#define INPUT_ROW(r) (xt + (yi0 + (r)) * W)
      ALL_TAPS(INPUT_ROW, xi0, AS_IS, "unroll")
#undef INPUT_ROW
    }
#if SUM_BLOCKS
#pragma unroll
    for (int j = 0; j < RB; ++j)
#pragma unroll
      for (int o = 0; o < OB; ++o) acc[j][o] += part[j][o];
#endif
  }
}

__kernel void conv_direct(CTENSOR(x), conv_images xi, CTENSOR(w), CTENSOR(bias), TENSOR(out), conv_images oi,
                          CTENSOR(res), int res_ns, conv_geometry g, int nob, int nyb) {
  const int in_ns = xi.ns, in_cs = xi.cs, in_ts = xi.ts, C = xi.c, T = xi.t, H = xi.h, W = xi.w;
  const int out_ns = oi.ns, out_cs = oi.cs, out_ts = oi.ts, O = oi.c, To = oi.t, Ho = oi.h, Wo = oi.w;
  const int pt = g.pt, ph = g.ph, pw = g.pw;
#if OB_FAST
  const int ob = get_global_id(0), x0 = get_global_id(1) * VW, z = get_global_id(2);
  const int y0 = (z % nyb) * RB, nt = z / nyb;
#else
  const int x0 = get_global_id(0) * VW, y0 = get_global_id(1) * RB, z = get_global_id(2);
  const int ob = z % nob, nt = z / nob;
#endif
  const int t = nt % To, n = nt / To;
  if (x0 >= Wo || y0 >= Ho || ob >= nob) return;

  vec acc[RB][OB];
#pragma unroll
  for (int o = 0; o < OB; ++o) {
    const float b = PTR(bias)[ob * OB + o];
#pragma unroll
    for (int j = 0; j < RB; ++j) acc[j][o] = (vec)(b);
  }
  const __global float* xn = PTR(x) + n * in_ns + (DEPTHWISE ? ob * in_cs : 0);
  const __global float* wp = PTR(w) + ob * (CIN * KT * KH * KW * OB);
  const int xi0 = x0 * SW - pw, yi0 = y0 * SH - ph;
  const bool columnsIn = xi0 >= 0 && xi0 + SEG <= W;
  const bool rowsIn = yi0 >= 0 && yi0 + ROWS_IN <= H && t * ST - pt >= 0 && t * ST - pt + KT <= T;
  if (columnsIn && rowsIn)
    accumulate(acc, xn, wp, CIN, in_cs, in_ts, t, T, pt, xi0, yi0, H, W, INTERIOR);
  else if (columnsIn)
    accumulate(acc, xn, wp, CIN, in_cs, in_ts, t, T, pt, xi0, yi0, H, W, ROWS_OUT);
  else
    accumulate(acc, xn, wp, CIN, in_cs, in_ts, t, T, pt, xi0, yi0, H, W, COLUMNS_OUT);

  const int full = x0 + VW <= Wo;
#pragma unroll
  for (int j = 0; j < RB; ++j) {
    const int y = y0 + j;
    if (y >= Ho) break;
#pragma unroll
    for (int o = 0; o < OB; ++o) {
      const int oc = ob * OB + o;
      if (oc >= O) break;
      const int at = oc * out_cs + t * out_ts + y * Wo + x0;
      vec v = acc[j][o];
      __global float* op = PTR(out) + n * out_ns + at;
#if HAS_RES
      const __global float* rp = PTR(res) + n * res_ns + at;
#endif
      if (full) {
#if HAS_RES
        v += VLOAD(rp);
#endif
        VSTORE(activate_vec(v), op);
      } else {
        lanes u;
        u.v = v;
        for (int i = 0; i < Wo - x0; ++i) {
#if HAS_RES
          u.s[i] += rp[i];
#endif
          op[i] = activate(u.s[i]);
        }
      }
    }
  }
}
