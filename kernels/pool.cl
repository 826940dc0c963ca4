// Average pooling (F.avg_pool2d, floor output sizes) on dense H×W planes.

// Non-overlapping windows without padding (kernel = stride, kw 2 or 4): BiDAStereo's
// 2×2 and 4×4 pools and 1×2 along x. Work-item (k, oy, plane) writes outputs
// 16k … 16k + 15 of a row from 16·kw inputs per window row, loaded as float16 vectors
// and summed with even/odd shuffles (PoCL does not vectorise this across work-items,
// and a work-item must do a fair amount of work to pay for itself).
inline float8 pair_sums(float16 v) { return v.even + v.odd; }

__kernel void avg_pool_blocks(CTENSOR(x), TENSOR(out), int h, int w, int oh, int ow, int kh, int kw) {
  const int ox0 = get_global_id(0) * 16, oy = get_global_id(1), q = get_global_id(2);
  if (ox0 >= ow || oy >= oh) return;
  __global const float* src = PTR(x) + (q * h + oy * kh) * w + ox0 * kw;
  __global float* dst = PTR(out) + (q * oh + oy) * ow + ox0;
  const float inv = 1.0f / (float)(kh * kw);
  if (ox0 + 16 <= ow) {
    float16 s = 0.0f;
    for (int dy = 0; dy < kh; ++dy) {
      __global const float* r = src + dy * w;
      if (kw == 2) {
        s += (float16)(pair_sums(vload16(0, r)), pair_sums(vload16(1, r)));
      } else {
        const float16 a = (float16)(pair_sums(vload16(0, r)), pair_sums(vload16(1, r)));
        const float16 b = (float16)(pair_sums(vload16(2, r)), pair_sums(vload16(3, r)));
        s += (float16)(pair_sums(a), pair_sums(b));
      }
    }
    vstore16(s * inv, 0, dst);
  } else {
    for (int i = 0; i < ow - ox0; ++i) {
      float s = 0.0f;
      for (int dy = 0; dy < kh; ++dy)
        for (int dx = 0; dx < kw; ++dx) s += src[dy * w + i * kw + dx];
      dst[i] = s * inv;
    }
  }
}

// Any window, stride and padding (RAFT-Stereo's 3×3 / 2 with padding 1): work-item
// (k, oy, plane) writes outputs of a row from column block_start(k) on, 16 lanes summed
// in the scalar order (window rows, then columns; a lane adds 0 where its column is
// padding). One output per work-item stayed scalar on PoCL (1.8–2.2 ms for
// RAFT-Stereo's 128 planes of 64×128, 0.7–0.8 ms this way).

// row[c0 + sw·l] for lane l, 0 outside [0, w).
inline __attribute__((always_inline)) float16 strided16(__global const float* row, int c0, int sw, int w) {
  if (c0 >= 0 && sw == 1 && c0 + 16 <= w) return vload16(0, row + c0);
  if (c0 >= 0 && sw == 2 && c0 + 32 <= w) return (float16)(vload16(0, row + c0).even, vload16(0, row + c0 + 16).even);
  float t[16];
  for (int l = 0; l < 16; ++l) {
    const int c = c0 + sw * l;
    t[l] = c >= 0 && c < w ? row[c] : 0.0f;
  }
  return vload16(0, t);
}

__kernel void avg_pool(CTENSOR(x), TENSOR(out), int h, int w, int oh, int ow, int kh, int kw, int sh, int sw, int ph,
                       int pw, int count_include_pad) {
  const int oy = get_global_id(1), q = get_global_id(2);
  if (16 * (int)get_global_id(0) >= ow || oy >= oh) return;
  const int ox0 = block_start(get_global_id(0), ow);
  // The window in padded coordinates, then its part inside the image.
  const int y0 = oy * sh - ph, y1 = min(y0 + kh, h + ph), ya = max(y0, 0), yb = min(y1, h);
  const int16 x0 = block_columns(ox0, ow) * sw - pw, x1 = min(x0 + kw, (int16)(w + pw));
  const int16 xa = max(x0, (int16)0), xb = min(x1, (int16)w);
  __global const float* xp = PTR(x) + q * h * w;
  float16 s = 0.0f;
  for (int y = ya; y < yb; ++y)
    for (int dx = 0; dx < kw; ++dx) s += strided16(xp + y * w, ox0 * sw - pw + dx, sw, w);
  const int16 count = count_include_pad ? (y1 - y0) * (x1 - x0) : (yb - ya) * (xb - xa);
  store16(s / convert_float16(count), PTR(out) + (q * oh + oy) * ow + ox0, ow - ox0);
}
