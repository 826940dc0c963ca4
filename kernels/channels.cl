// Per-pixel operations over the channels of NCHW tensors (LayerNorm over C, softmax over
// C). Work-item (k, n) takes the run of up to 16 pixels starting at 16k of item n as one
// float16 per channel (channels `plane` apart), so the channel loops run on vectors:
// PoCL does not vectorise across work-items whose code contains a loop. Lanes past the
// end of the plane hold zeros and are not stored.

inline float16 load_run(__global const float* p, int count) {
  if (count == 16) return vload16(0, p);
  float16 v = 0.0f;
  float* e = (float*)&v;
  for (int i = 0; i < count; ++i) e[i] = p[i];
  return v;
}

inline void store_run(float16 v, __global float* p, int count) {
  if (count == 16) {
    vstore16(v, 0, p);
    return;
  }
  const float* e = (const float*)&v;
  for (int i = 0; i < count; ++i) p[i] = e[i];
}

// LayerNorm over the channels of each pixel (biased variance), then weight[c], bias[c].
// Shifted sums as in norm.cl, the shift m0 being the mean from a first pass: mean =
// m0 + dm, outputs ((x − m0) − dm)·rstd·w + b.
__kernel void layer_norm_channels(CTENSOR(x), int x_ns, CTENSOR(weight), CTENSOR(bias), TENSOR(out), int out_ns,
                                  int channels, int plane, float eps) {
  const int p0 = get_global_id(0) * 16, n = get_global_id(1);
  if (p0 >= plane) return;
  const int count = min(16, plane - p0);
  __global const float* xp = PTR(x) + n * x_ns + p0;
  __global float* op = PTR(out) + n * out_ns + p0;
  float16 s = 0.0f;
  for (int c = 0; c < channels; ++c) s += load_run(xp + c * plane, count);
  const float16 m0 = s / (float)channels;
  float16 d1 = 0.0f, d2 = 0.0f;
  for (int c = 0; c < channels; ++c) {
    const float16 d = load_run(xp + c * plane, count) - m0;
    d1 += d;
    d2 += d * d;
  }
  const float16 dm = d1 / (float)channels;
  const float16 rstd = 1.0f / sqrt(fmax(d2 / (float)channels - dm * dm, 0.0f) + eps);
  const __global float* w = PTR(weight);
  const __global float* b = PTR(bias);
  for (int c = 0; c < channels; ++c)
    store_run(((load_run(xp + c * plane, count) - m0) - dm) * rstd * w[c] + b[c], op + c * plane, count);
}

// Softmax over the channels of each pixel; the maximum is subtracted first so exp
// cannot overflow.
__kernel void softmax_channels(CTENSOR(x), int x_ns, TENSOR(out), int out_ns, int channels, int plane) {
  const int p0 = get_global_id(0) * 16, n = get_global_id(1);
  if (p0 >= plane) return;
  const int count = min(16, plane - p0);
  __global const float* xp = PTR(x) + n * x_ns + p0;
  __global float* op = PTR(out) + n * out_ns + p0;
  float16 m = load_run(xp, count);
  for (int c = 1; c < channels; ++c) m = fmax(m, load_run(xp + c * plane, count));
  float16 s = 0.0f;
  for (int c = 0; c < channels; ++c) s += exp(load_run(xp + c * plane, count) - m);
  const float16 inv = 1.0f / s;
  for (int c = 0; c < channels; ++c) store_run(exp(load_run(xp + c * plane, count) - m) * inv, op + c * plane, count);
}

// IGEV's initial disparity: softmax over the D channels (candidates d = 0 … D−1) of each
// pixel, then Σ_d d · p_d (disparity_regression). out (N, 1, H, W). The sums run in blocks
// of 8 candidates: a plain running sum over 128 terms of up to 127·p loses ~1e-6 of the
// result, which the iterations then carry into the geo lookups (PyTorch sums pairwise).
#define REGRESSION_BLOCK 8
__kernel void disparity_regression(CTENSOR(x), int x_ns, TENSOR(out), int out_ns, int channels, int plane) {
  const int p0 = get_global_id(0) * 16, n = get_global_id(1);
  if (p0 >= plane) return;
  const int count = min(16, plane - p0);
  __global const float* xp = PTR(x) + n * x_ns + p0;
  float16 m = load_run(xp, count);
  for (int c = 1; c < channels; ++c) m = fmax(m, load_run(xp + c * plane, count));
  float16 s = 0.0f;
  for (int c0 = 0; c0 < channels; c0 += REGRESSION_BLOCK) {
    float16 part = 0.0f;
    for (int c = c0; c < min(c0 + REGRESSION_BLOCK, channels); ++c) part += exp(load_run(xp + c * plane, count) - m);
    s += part;
  }
  const float16 inv = 1.0f / s;
  float16 d = 0.0f;
  for (int c0 = 0; c0 < channels; c0 += REGRESSION_BLOCK) {
    float16 part = 0.0f;
    for (int c = c0; c < min(c0 + REGRESSION_BLOCK, channels); ++c)
      part += (exp(load_run(xp + c * plane, count) - m) * inv) * (float)c;
    d += part;
  }
  store_run(d, PTR(out) + n * out_ns + p0, count);
}
