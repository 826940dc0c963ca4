// Transposed convolution with kernel 4, stride 2, padding 1 (PyTorch ConvTranspose2d/3d,
// IGEV's ×2 up-sampling), as a gather: output o along an axis receives input i with
// kernel tap k = o + 1 − 2i, i.e. two taps per axis — (i, k) = ((o+1)/2, o+1−2·((o+1)/2))
// and (i − 1, k + 2). A work-item computes output columns 2m and 2m+1 of 8 consecutive
// inputs m (float8 lanes; inputs m−1, m, m+1) for OB output channels of one output row
// (and frame): explicitly vectorised, since the channel loop kept PoCL from vectorising
// across work-items. KT = 4 for 3-D (frames transposed too), 1 for 2-D (T = To = 1).
// Weights packed by the host as [O/OB][C][KT][4][4][OB]; bias as [O/OB·OB].
#ifndef OB
#define OB 2
#endif
#ifndef KT
#define KT 4
#endif

// row[i0 + l] for lane l, zero outside [0, W).
inline float8 load8_or_zero(__global const float* row, int i0, int W) {
  if (i0 >= 0 && i0 + 8 <= W) return vload8(0, row + i0);
  float t[8];
  for (int l = 0; l < 8; ++l) t[l] = i0 + l >= 0 && i0 + l < W ? row[i0 + l] : 0.0f;
  return vload8(0, t);
}

DEFINE_ACTIVATE(float16)

__kernel void conv_transpose_x2(CTENSOR(x), int in_ns, int C, int T, int H, int W, CTENSOR(w), CTENSOR(bias),
                                TENSOR(out), int out_ns, int O, int nob) {
  const int m0 = 8 * get_global_id(0), yo = get_global_id(1), z = get_global_id(2);
  if (m0 >= W) return;
  const int ob = z % nob, rest = z / nob;
  const int To = KT == 1 ? 1 : 2 * T, to = rest % To, n = rest / To;
  const int Ho = 2 * H, Wo = 2 * W;
  float8 even[OB], odd[OB];
#pragma unroll
  for (int o = 0; o < OB; ++o) even[o] = odd[o] = PTR(bias)[ob * OB + o];

  // Row taps (and frame taps for 3-D): input index and kernel index of each of the two.
  const int ya = (yo + 1) >> 1, kya = yo + 1 - 2 * ya;
#if KT == 1
  const int ta = 0, kta = 0, ntaps_t = 1;
#else
  const int ta = (to + 1) >> 1, kta = to + 1 - 2 * ta, ntaps_t = 2;
#endif
  const int plane = H * W, cs = T * plane;
  const __global float* wp = PTR(w) + ob * (C * KT * 16 * OB);
  // Each input channel's taps are summed apart, then added (two-level summation, as the
  // 3-D convs in conv.cl).
  for (int c = 0; c < C; ++c) {
    float8 pe[OB], po[OB];
#pragma unroll
    for (int o = 0; o < OB; ++o) pe[o] = po[o] = 0.0f;
    const __global float* xc = PTR(x) + n * in_ns + c * cs;
    for (int a = 0; a < ntaps_t; ++a) {
      const int ti = ta - a, kt = kta + 2 * a;
      if (ti < 0 || ti >= T) continue;
      for (int b = 0; b < 2; ++b) {
        const int yi = ya - b, ky = kya + 2 * b;
        if (yi < 0 || yi >= H) continue;
        const __global float* row = xc + ti * plane + yi * W;
        const float8 xl = load8_or_zero(row, m0 - 1, W), xm = load8_or_zero(row, m0, W);
        const float8 xr = load8_or_zero(row, m0 + 1, W);
        // Column 2m: (m, k 1) and (m − 1, k 3); column 2m+1: (m + 1, k 0) and (m, k 2).
        const __global float* wk = wp + ((c * KT + kt) * 4 + ky) * 4 * OB;
#pragma unroll
        for (int o = 0; o < OB; ++o) {
          pe[o] = fma(xm, (float8)(wk[1 * OB + o]), fma(xl, (float8)(wk[3 * OB + o]), pe[o]));
          po[o] = fma(xr, (float8)(wk[0 * OB + o]), fma(xm, (float8)(wk[2 * OB + o]), po[o]));
        }
      }
    }
#pragma unroll
    for (int o = 0; o < OB; ++o) {
      even[o] += pe[o];
      odd[o] += po[o];
    }
  }
  const int oplane = To * Ho * Wo, count = min(16, Wo - 2 * m0);
  __global float* op = PTR(out) + n * out_ns + (to * Ho + yo) * Wo + 2 * m0;
#pragma unroll
  for (int o = 0; o < OB; ++o) {
    const int oc = ob * OB + o;
    if (oc >= O) break;
    // Columns 2m, 2m+1 interleaved.
    const float16 v = shuffle2(even[o], odd[o], (uint16)(0, 8, 1, 9, 2, 10, 3, 11, 4, 12, 5, 13, 6, 14, 7, 15));
    store16(activate_float16(v), op + oc * oplane, count);
  }
}
