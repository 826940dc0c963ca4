// Prepended to every program. Tensors arrive as (pointer, element offset); kernels
// that accept channel views also take the batch stride in elements.
#define TENSOR(name) __global float* name##_base, int name##_off
#define CTENSOR(name) __global const float* name##_base, int name##_off
#define PTR(name) (name##_base + name##_off)

// Helpers pass float16 by value; clang notes that without AVX-512 that changes their
// call ABI (-Wpsabi), which cannot matter inside one program whose helpers are all
// inlined, and PoCL printed a count of those notes to stderr on every cold build.
#ifdef __clang__
#pragma clang diagnostic ignored "-Wpsabi"
#endif

// Convolution geometry, passed by value (mirrored in net/ops/conv_core.h, whose
// static_asserts pin the layout: ints only, so no padding on either side).
// conv_images: n items of t images of c channels of h×w pixels; item i starts at i·ns,
// channel c at c·cs, image t at t·ts (elements, from the tensor's offset).
typedef struct {
  int n, c, t, h, w;
  int ns, cs, ts;
} conv_images;
// Kernel, strides and zero padding over (t, h, w), and the groups.
typedef struct {
  int kt, kh, kw;
  int st, sh, sw;
  int pt, ph, pw;
  int groups;
} conv_geometry;

// GELU with erf, erf by Abramowitz and Stegun's formula 7.1.26 (Handbook of
// Mathematical Functions, 1964): 1 − (a1·t + … + a5·t⁵)·exp(−u²), t = 1/(1 + p·u),
// |error| ≤ 1.5e-7, so GELU's stays below 1e-7·|x|. FMAs, one division and exp: on
// the 1.08 M outputs of one pass of BiDAStereo's 1×1×15 384→128 conv (Zen 2, PoCL)
// it cost 4 ms where PoCL's erf cost 15. gelu_T(x) for float and vector types T.
#define DEFINE_GELU(T)                                                                            \
  __attribute__((always_inline)) inline T gelu_##T(T x) {                                        \
    const T u = fabs(x) * 0.70710678118654752f, t = 1.0f / (1.0f + 0.3275911f * u);               \
    const T p = ((((1.061405429f * t - 1.453152027f) * t + 1.421413741f) * t - 0.284496736f) * t + \
                 0.254829592f) * t;                                                               \
    return 0.5f * x * (1.0f + copysign(1.0f - p * exp(-u * u), x));                               \
  }
DEFINE_GELU(float)
inline float sigmoid_f(float x) { return 1.0f / (1.0f + exp(-x)); }
inline float leaky01(float x) { return x > 0.0f ? x : 0.1f * x; }
inline float leaky001(float x) { return x > 0.0f ? x : 0.01f * x; }

// Epilogue codes shared by the host (net/ops/activation.h) and every kernel that fuses
// one. The activation is a build option (-DACT=n), not an argument: a runtime switch
// over erf/exp/tanh keeps PoCL from vectorising the work-group loop.
#define ACT_NONE 0
#define ACT_RELU 1
#define ACT_LEAKY01 2
#define ACT_GELU 3
#define ACT_SIGMOID 4
#define ACT_TANH 5
#define ACT_RELU6 6
#define ACT_LEAKY001 7

#ifndef ACT
#define ACT ACT_NONE
#endif
inline float activate(float x) {
  switch (ACT) {
    case ACT_RELU: return fmax(x, 0.0f);
    case ACT_LEAKY01: return leaky01(x);
    case ACT_GELU: return gelu_float(x);
    case ACT_SIGMOID: return sigmoid_f(x);
    case ACT_TANH: return tanh(x);
    case ACT_RELU6: return fmin(fmax(x, 0.0f), 6.0f);
    case ACT_LEAKY001: return leaky001(x);
    default: return x;
  }
}

// A float16's lanes one by one (the partial blocks of the explicitly vectorised kernels).
typedef union {
  float16 v;
  float s[16];
} lanes16;

// activate_T(x): the epilogue on a whole vector of type T (PoCL's vector exp/tanh
// are SIMD; per-lane calls to activate() would not be). Same cases as activate().
#define DEFINE_ACTIVATE(T)                                                       \
  DEFINE_GELU(T)                                                                 \
  __attribute__((always_inline)) inline T activate_##T(T x) {                    \
    switch (ACT) {                                                               \
      case ACT_RELU: return fmax(x, (T)(0.0f));                                  \
      case ACT_LEAKY01: return select(0.1f * x, x, x > (T)(0.0f));               \
      case ACT_GELU: return gelu_##T(x);                                         \
      case ACT_SIGMOID: return 1.0f / (1.0f + exp(-x));                          \
      case ACT_TANH: return tanh(x);                                             \
      case ACT_RELU6: return fmin(fmax(x, (T)(0.0f)), (T)(6.0f));                \
      case ACT_LEAKY001: return select(0.01f * x, x, x > (T)(0.0f));             \
      default: return x;                                                         \
    }                                                                            \
  }

// ---- Bilinear sampling with PyTorch grid_sample semantics (align_corners=True, zeros) ----
// Each helper is defined for float (kernels PoCL vectorises across work-items) and for
// float16 (explicitly vectorised kernels: 16 pixels per work-item), with the same
// operations, so both give identical results.

// The sampling coordinate as the release computes it: normalised by the caller
// (2·s/(size−1) − 1) and unnormalised by grid_sample ((g+1)·((size−1)/2)), in float32.
// The round trip moves s by up to an ulp of g times size/2; at steep gradients that is
// visible (1e-4 on the stabilizer's disparities without it, 2e-6 with it).
#define DEFINE_GRID_COORDINATE(NAME, F)                  \
  inline F NAME(F s, int size) {                         \
    if (size <= 1) return s;                             \
    const F g = 2.0f * s / (float)(size - 1) - 1.0f;     \
    return (g + 1.0f) * ((float)(size - 1) * 0.5f);      \
  }
DEFINE_GRID_COORDINATE(grid_coordinate, float)
DEFINE_GRID_COORDINATE(grid_coordinate16, float16)

// The two taps of a sample coordinate along one axis: indices clamped into the image so
// every load is in bounds, weights zeroed for taps outside it. Coordinates are clamped
// to [-2, size+1] first so the int conversion is defined; that keeps taps outside the
// image outside it. (The tests on a+1 are written as tests on a: compared as a+1, LLVM
// forms an overflow intrinsic that keeps PoCL from vectorising the work-group loop.)
// Integer vector min/max/clamp take vector bounds in every kernel: Oclgrind 21.10 reads
// the scalar-bound forms (min(int16, int), clamp(int16, int, int)) from uninitialised
// lanes, so their results there are garbage.
#define DEFINE_AXIS_TAPS(NAME, F, I, TO_INT)                                   \
  inline void NAME(F s, int size, I* i0, I* i1, F* w0, F* w1) {                \
    s = clamp(s, -2.0f, (float)size + 1.0f);                                   \
    const F f = floor(s);                                                      \
    const I a = TO_INT(f);                                                     \
    const F t = s - f;                                                         \
    *w0 = select((F)0.0f, 1.0f - t, (I)(a >= 0 && a < size));                 \
    *w1 = select((F)0.0f, t, (I)(a >= -1 && a < size - 1));                    \
    *i0 = clamp(a, (I)0, (I)(size - 1));                                       \
    *i1 = clamp(a, (I)(-1), (I)(size - 2)) + 1;                                \
  }
DEFINE_AXIS_TAPS(axis_taps, float, int, (int))
DEFINE_AXIS_TAPS(axis_taps16, float16, int16, convert_int16)

// ---- 16-lane gathers for explicitly vectorised kernels ----
// Lane l of a block of 16 pixels starting at column x0 reads row[i0.l] and row[i1.l],
// the two taps of one axis. With a smooth flow, i0.l − (x0 + l) takes at most a few
// distinct values over a block (usually one), and i1 = i0 + 1: then each tap is a few
// unaligned vector loads at those shifts, blended by lane. Otherwise (at the image
// borders, where indices are clamped, or with rough flows) 32 scalar loads. (Variable
// permutes would be the natural tool, but PoCL expands shuffle2 with a runtime mask
// into per-lane code.)
#define GATHER_SHIFTS 4

typedef struct {
  int16 i0, i1;
  int16 shift;           // i0 − (x0 + lane)
  int first, count, x0;  // the shifts first .. first + count − 1; count 0 = per-lane loads
} gather16;

inline int hmin16(int16 v) {
  const int8 a = min(v.lo, v.hi);
  const int4 b = min(a.lo, a.hi);
  const int2 c = min(b.lo, b.hi);
  return min(c.x, c.y);
}
inline int hmax16(int16 v) {
  const int8 a = max(v.lo, v.hi);
  const int4 b = max(a.lo, a.hi);
  const int2 c = max(b.lo, b.hi);
  return max(c.x, c.y);
}

#define LANES16 ((int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))

// p[i.l] for lane l: 16 scalar loads through a private row, the per-lane path of every
// gather here and in the kernels (PoCL emits no vector gather for them).
inline __attribute__((always_inline)) float16 load16_at(__global const float* p, int16 i) {
  int j[16];
  float t[16];
  vstore16(i, 0, j);
  for (int l = 0; l < 16; ++l) t[l] = p[j[l]];
  return vload16(0, t);
}

// `len` is the row length: every vector load of the fast path must lie inside the row.
inline __attribute__((always_inline)) gather16 make_gather16(int16 i0, int16 i1, int x0, int len) {
  gather16 g;
  g.i0 = i0;
  g.i1 = i1;
  g.x0 = x0;
  g.shift = i0 - (x0 + LANES16);
  g.first = hmin16(g.shift);
  const int last = hmax16(g.shift);
  const bool fast = last - g.first < GATHER_SHIFTS && all(i1 == i0 + 1) && x0 + g.first >= 0 && x0 + last + 17 <= len;
  g.count = fast ? last - g.first + 1 : 0;
  return g;
}

// The two taps' values: v0 at i0, v1 at i1.
inline __attribute__((always_inline)) void gather16_taps(__global const float* row, const gather16* g, float16* v0,
                                                         float16* v1) {
  if (g->count > 0) {
    __global const float* p = row + g->x0 + g->first;
    *v0 = vload16(0, p);
    *v1 = vload16(0, p + 1);
    for (int j = 1; j < g->count; ++j) {
      const int16 here = g->shift == g->first + j;
      *v0 = select(*v0, vload16(0, p + j), here);
      *v1 = select(*v1, vload16(0, p + j + 1), here);
    }
  } else {
    *v0 = load16_at(row, g->i0);
    *v1 = load16_at(row, g->i1);
  }
}

// Linear samples (grid_sample's round trip, zeros outside) of 16 rows of `wl` values,
// rows `wl` apart: lane l samples row col.l at s.l (the correlation rows of RAFT-Stereo's
// and IGEV-Stereo's lookups, one row per pixel).
inline __attribute__((always_inline)) float16 row_samples16(__global const float* cr, int wl, int16 col, float16 s) {
  int16 i0, i1;
  float16 w0, w1;
  axis_taps16(grid_coordinate16(s, wl), wl, &i0, &i1, &w0, &w1);
  return load16_at(cr, col * wl + i0) * w0 + load16_at(cr, col * wl + i1) * w1;
}

// The first column of block `b` of a row of W pixels: blocks of 16 from the left, the
// last one moved left to end at the row's end (it overlaps its neighbour, whose values
// it recomputes identically), so no block straddles the end when W ≥ 16.
inline int block_start(int b, int W) { return min(16 * b, max(W - 16, 0)); }

// The 16 pixel columns of a block starting at x0; lanes past the row's end (W < 16 only)
// repeat its last pixel (they are computed and not stored).
inline int16 block_columns(int x0, int W) { return min(x0 + LANES16, (int16)(W - 1)); }

// row[clamp(x0 + l, 0, len − 1)] for l < 16: a vector load unless the block reaches past
// either end of the row.
inline __attribute__((always_inline)) float16 load16_clamped(__global const float* row, int x0, int len) {
  if (x0 >= 0 && x0 + 16 <= len) return vload16(0, row + x0);
  float t[16];
  for (int l = 0; l < 16; ++l) t[l] = row[clamp(x0 + l, 0, len - 1)];
  return vload16(0, t);
}

// 16 values as a vector store, or only the first `n` of them (a row's last block).
inline __attribute__((always_inline)) void store16(float16 v, __global float* p, int n) {
  if (n >= 16) {
    vstore16(v, 0, p);
  } else {
    float t[16];
    vstore16(v, 0, t);
    for (int l = 0; l < n; ++l) p[l] = t[l];
  }
}
