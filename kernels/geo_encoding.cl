// IGEV-Stereo's Combined_Geo_Encoding_Volume lookup
// (third_party/IGEV-Stereo/core/geometry.py). Per pixel (x, y) and
// level i, with the current disparity d and taps k = −R … R:
//   geo:  G_i[c] along the disparity axis at d/2^i + k (GEO_C channels, channel c·TAPS + k)
//   corr: C_i[y][x] along the right-image columns at x/2^i − d/2^i + k
// both linear with grid_sample's align_corners=True round trip and zeros outside;
// output channels per level [geo GEO_C·TAPS, corr TAPS]. Loop-free body (all unrolled)
// so PoCL vectorises across x. Grid: (w, h, N).
#ifndef RADIUS
#define RADIUS 4
#endif
#ifndef GEO_C
#define GEO_C 8
#endif
#define TAPS (2 * RADIUS + 1)

inline float sample_line(__global const float* v, long step, float s, int size) {
  int i0, i1;
  float w0, w1;
  axis_taps(grid_coordinate(s, size), size, &i0, &i1, &w0, &w1);
  return v[i0 * step] * w0 + v[i1 * step] * w1;
}

// One level: geo (N, GEO_C, Dl, h, w) dense, corr (N, h, w, wl) dense.
__kernel void geo_lookup(CTENSOR(geo), int Dl, CTENSOR(corr), int wl, CTENSOR(disp), int disp_ns, TENSOR(out),
                         int out_ns, int h, int w, int level) {
  const int x = get_global_id(0), y = get_global_id(1), n = get_global_id(2);
  if (x >= w) return;
  const int plane = h * w;
  const float scale = (float)(1 << level);
  const float d = PTR(disp)[n * disp_ns + y * w + x] / scale;
  const float q0 = (float)x / scale - d;
  __global float* o = PTR(out) + n * out_ns + level * (GEO_C + 1) * TAPS * plane + y * w + x;
  __global const float* g = PTR(geo) + (long)n * GEO_C * Dl * plane + y * w + x;
  __global const float* cr = PTR(corr) + (((long)n * h + y) * w + x) * wl;
#pragma unroll
  for (int k = 0; k < TAPS; ++k) {
    int i0, i1;
    float w0, w1;
    axis_taps(grid_coordinate((float)(k - RADIUS) + d, Dl), Dl, &i0, &i1, &w0, &w1);
#pragma unroll
    for (int c = 0; c < GEO_C; ++c) {
      __global const float* gc = g + (long)c * Dl * plane;
      o[(c * TAPS + k) * plane] = gc[(long)i0 * plane] * w0 + gc[(long)i1 * plane] * w1;
    }
    o[(GEO_C * TAPS + k) * plane] = sample_line(cr, 1, q0 + (float)(k - RADIUS), wl);
  }
}
