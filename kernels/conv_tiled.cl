// The convolution as a tiled implicit GEMM, for GPUs: out[m][o] = Σ_k A[m][k]·B[k][o]
// with m an output pixel (over every item and image), o an output channel of the group,
// k = (input channel, tap). A is never formed: each work-group stages a TK×TM slice of
// it from the input (zeros for taps in the padding) and the TK×TN slice of the weights
// in local memory, then every work-item accumulates RM pixels × RN channels in
// registers, so a staged value serves RN (input) or RM (weight) FMAs from registers and
// TN/RN (or TM/RM) work-items from local memory.
//
// Work-group (TM/RM, TN/RN, 1): work-item (lx, ly) owns pixels lx + i·TM/RM and channels
// ly + j·TN/RN, so neighbouring work-items read neighbouring local words and write
// neighbouring output pixels. Grid dimension 2 runs over the groups.
// Weights in PyTorch layout (O, C/groups, KT, KH, KW): for a group, row o of B is
// contiguous in k, read by TK consecutive work-items. Geometry: common.cl's conv_images
// and conv_geometry; the kernel size and strides are build options (KT…SW), so the
// decomposition of k into taps divides by constants.
#ifndef TM
#define TM 64
#endif
#ifndef TN
#define TN 64
#endif
#ifndef RM
#define RM 4
#endif
#ifndef RN
#define RN 4
#endif
#ifndef TK
#define TK 16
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
#ifndef HAS_RES
#define HAS_RES 0
#endif

#define WX (TM / RM)
#define WY (TN / RN)
#define WG (WX * WY)
#define TAPS (KT * KH * KW)
// Each work-item stages the same pixel column of A at every step (its decomposition is
// hoisted out of the k loop), and every tile splits evenly over the work-group.
#if TM % RM || TN % RN || WG % TM || (TK * TM) % WG || (TK * TN) % WG
#error "conv_tiled: tile sizes do not divide the work-group"
#endif

// The output pixel m as (item, image, row, column).
typedef struct {
  int n, t, y, x;
} pixel;

inline pixel pixel_of(int m, conv_images o) {
  pixel p;
  p.x = m % o.w;
  m /= o.w;
  p.y = m % o.h;
  m /= o.h;
  p.t = m % o.t;
  p.n = m / o.t;
  return p;
}

__kernel __attribute__((reqd_work_group_size(WX, WY, 1))) void conv_tiled(
    CTENSOR(x), conv_images xi, CTENSOR(w), CTENSOR(bias), TENSOR(out), conv_images oi, CTENSOR(res), int res_ns,
    conv_geometry g) {
  __local float As[TK][TM];
  __local float Bs[TK][TN];
  const int lx = get_local_id(0), ly = get_local_id(1), tid = ly * WX + lx;
  const int m0 = get_group_id(0) * TM, o0 = get_group_id(1) * TN, grp = get_group_id(2);
  const int cg = xi.c / g.groups, og = oi.c / g.groups, K = cg * TAPS;
  const int M = oi.n * oi.t * oi.h * oi.w;

  // The pixel whose column of A this work-item stages.
  const int am = tid % TM, ak = tid / TM;
  const bool mIn = m0 + am < M;
  const pixel ap = pixel_of(mIn ? m0 + am : 0, oi);
  const __global float* xb = PTR(x) + ap.n * xi.ns + grp * cg * xi.cs;
  const int ti0 = ap.t * ST - g.pt, yi0 = ap.y * SH - g.ph, xi0 = ap.x * SW - g.pw;
  const __global float* wg = PTR(w) + grp * og * K;

  float acc[RM][RN];
#pragma unroll
  for (int i = 0; i < RM; ++i)
#pragma unroll
    for (int j = 0; j < RN; ++j) acc[i][j] = 0.0f;

  for (int k0 = 0; k0 < K; k0 += TK) {
#pragma unroll
    for (int l = 0; l < TK * TM / WG; ++l) {
      const int kk = ak + l * (WG / TM), k = k0 + kk;
      const int c = k / TAPS, r = k % TAPS;
      const int ti = ti0 + r / (KH * KW), yi = yi0 + (r / KW) % KH, xx = xi0 + r % KW;
      const bool in = mIn && k < K && ti >= 0 && ti < xi.t && yi >= 0 && yi < xi.h && xx >= 0 && xx < xi.w;
      As[kk][am] = in ? xb[c * xi.cs + ti * xi.ts + yi * xi.w + xx] : 0.0f;
    }
#pragma unroll
    for (int l = 0; l < TK * TN / WG; ++l) {
      const int e = tid + l * WG, kk = e % TK, o = o0 + e / TK, k = k0 + kk;
      Bs[kk][e / TK] = k < K && o < og ? wg[o * K + k] : 0.0f;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
#pragma unroll
    for (int kk = 0; kk < TK; ++kk) {
      float a[RM], b[RN];
#pragma unroll
      for (int i = 0; i < RM; ++i) a[i] = As[kk][lx + i * WX];
#pragma unroll
      for (int j = 0; j < RN; ++j) b[j] = Bs[kk][ly + j * WY];
#pragma unroll
      for (int i = 0; i < RM; ++i)
#pragma unroll
        for (int j = 0; j < RN; ++j) acc[i][j] = fma(a[i], b[j], acc[i][j]);
    }
    barrier(CLK_LOCAL_MEM_FENCE);
  }

#pragma unroll
  for (int i = 0; i < RM; ++i) {
    const int m = m0 + lx + i * WX;
    if (m >= M) break;
    const pixel p = pixel_of(m, oi);
    const int pixelAt = p.t * oi.ts + p.y * oi.w + p.x;
#pragma unroll
    for (int j = 0; j < RN; ++j) {
      const int o = o0 + ly + j * WY;
      if (o >= og) break;
      const int oc = grp * og + o, at = oc * oi.cs + pixelAt;
      float v = acc[i][j] + PTR(bias)[oc];
#if HAS_RES
      v += PTR(res)[p.n * res_ns + at];
#endif
      PTR(out)[p.n * oi.ns + at] = activate(v);
    }
  }
}
