// IGEV-Stereo's Combined_Geo_Encoding_Volume lookup
// (third_party/IGEV-Stereo/core/geometry.py). Per pixel (x, y) and
// level i, with the current disparity d and taps k = −R … R:
//   geo:  G_i[c] along the disparity axis at d/2^i + k (GEO_C channels, channel c·TAPS + k)
//   corr: C_i[y][x] along the right-image columns at x/2^i − d/2^i + k
// both linear with grid_sample's align_corners=True round trip and zeros outside;
// output channels per level [geo GEO_C·TAPS, corr TAPS]. Work-item (block of 16
// columns from block_start, y, n), explicitly vectorised (PoCL left the one-pixel form
// scalar): with a smooth disparity a block's geo taps lie on a few disparity planes,
// each one vector load per channel. Grid: (⌈w/16⌉, h, N).
#ifndef RADIUS
#define RADIUS 4
#endif
#ifndef GEO_C
#define GEO_C 8
#endif
#define TAPS (2 * RADIUS + 1)

// Lane l of plane i0.l and of plane i1.l at column g + col.l, from a channel's planes
// `plane` apart: with `blend`, vector loads of planes lo … hi (the few a smooth
// disparity touches, in a row of at least 16 consecutive columns) blended by lane, else
// lane by lane.
inline __attribute__((always_inline)) void plane_taps16(__global const float* g, int plane, int16 i0, int16 i1,
                                                        int16 col, int lo, int hi, bool blend, float16* v0,
                                                        float16* v1) {
  if (blend) {
    for (int j = lo; j <= hi; ++j) {
      const float16 v = vload16(0, g + j * plane);
      *v0 = select(*v0, v, i0 == j);
      *v1 = select(*v1, v, i1 == j);
    }
    return;
  }
  *v0 = load16_at(g, i0 * plane + col);
  *v1 = load16_at(g, i1 * plane + col);
}

// One level: geo (N, GEO_C, Dl, h, w) dense, corr (N, h, w, wl) dense.
__kernel void geo_lookup(CTENSOR(geo), int Dl, CTENSOR(corr), int wl, CTENSOR(disp), int disp_ns, TENSOR(out),
                         int out_ns, int h, int w, int level) {
  const int y = get_global_id(1), n = get_global_id(2);
  if (16 * (int)get_global_id(0) >= w) return;
  const int x0 = block_start(get_global_id(0), w), plane = h * w;
  const float scale = (float)(1 << level);
  const int16 col = block_columns(x0, w) - x0;  // lanes past a row narrower than 16: its last column
  const float16 d = load16_clamped(PTR(disp) + n * disp_ns + y * w, x0, w) / scale;
  const float16 q0 = convert_float16(x0 + col) / scale - d;
  __global float* o = PTR(out) + n * out_ns + level * (GEO_C + 1) * TAPS * plane + y * w + x0;
  __global const float* g = PTR(geo) + n * GEO_C * Dl * plane + y * w + x0;
  __global const float* cr = PTR(corr) + ((n * h + y) * w + x0) * wl;
  const int count = w - x0;
  for (int k = 0; k < TAPS; ++k) {
    int16 i0, i1;
    float16 w0, w1;
    axis_taps16(grid_coordinate16((float)(k - RADIUS) + d, Dl), Dl, &i0, &i1, &w0, &w1);
    // The same planes for every channel.
    const int lo = hmin16(i0), hi = hmax16(i1);
    const bool blend = w >= 16 && hi - lo < 4;
    for (int c = 0; c < GEO_C; ++c) {
      float16 v0 = 0.0f, v1 = 0.0f;
      plane_taps16(g + c * Dl * plane, plane, i0, i1, col, lo, hi, blend, &v0, &v1);
      store16(v0 * w0 + v1 * w1, o + (c * TAPS + k) * plane, count);
    }
    store16(row_samples16(cr, wl, col, q0 + (float)(k - RADIUS)), o + (GEO_C * TAPS + k) * plane, count);
  }
}
