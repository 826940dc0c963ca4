// The fallback convolution for what conv_direct does not vectorise (grouped convs that
// are not depthwise, strides above 2): one output element per work-item, every size a
// runtime argument, weights in PyTorch layout (O, C/groups, KT, KH, KW). Geometry as in
// common.cl's conv_images and conv_geometry.
#ifndef HAS_RES
#define HAS_RES 0
#endif

__kernel void conv_generic(CTENSOR(x), conv_images xi, CTENSOR(w), CTENSOR(bias), TENSOR(out), conv_images oi,
                           CTENSOR(res), int res_ns, conv_geometry g) {
  const int xo = get_global_id(0), yo = get_global_id(1), z = get_global_id(2);
  if (xo >= oi.w || yo >= oi.h) return;
  const int o = z % oi.c, nt = z / oi.c;
  const int t = nt % oi.t, n = nt / oi.t;
  const int cg = xi.c / g.groups, c0 = (o / (oi.c / g.groups)) * cg;
  float acc = PTR(bias)[o];
  const __global float* wo = PTR(w) + o * cg * g.kt * g.kh * g.kw;
  for (int c = 0; c < cg; ++c) {
    const __global float* xc = PTR(x) + n * xi.ns + (c0 + c) * xi.cs;
    for (int a = 0; a < g.kt; ++a) {
      const int ti = t * g.st + a - g.pt;
      if (ti < 0 || ti >= xi.t) continue;
      for (int b = 0; b < g.kh; ++b) {
        const int yi = yo * g.sh + b - g.ph;
        if (yi < 0 || yi >= xi.h) continue;
        const __global float* row = xc + ti * xi.ts + yi * xi.w;
        const __global float* wr = wo + ((c * g.kt + a) * g.kh + b) * g.kw;
        for (int d = 0; d < g.kw; ++d) {
          const int xx = xo * g.sw + d - g.pw;
          if (xx >= 0 && xx < xi.w) acc = fma(row[xx], wr[d], acc);
        }
      }
    }
  }
  const int at = o * oi.cs + t * oi.ts + yo * oi.w + xo;
#if HAS_RES
  acc += PTR(res)[n * res_ns + at];
#endif
  PTR(out)[n * oi.ns + at] = activate(acc);
}
