// RAFT's convex upsampling: output pixel (y·r + i, x·r + j) is a convex combination of
// the 3×3 neighbourhood of low-resolution pixel (y, x) (zero outside the map), the
// weights a softmax over the 9 mask channels k·r² + i·r + j (k = (dy+1)·3 + (dx+1)).

// One work-item per output pixel: the softmax once, then up to UP_CHANNELS flow channels
// (a constant, unrolled loop: PoCL vectorises the work-group loop only around loop-free
// bodies). Grid: (r·W, r·H, N · channel blocks), dimension 0 ordered j·W + x so that
// neighbouring work-items read neighbouring mask and flow pixels (contiguous vector
// loads; the strided output stores are the cheaper side: 1 to 4 channels against 9
// mask channels).
#define UP_CHANNELS 4

// The unnormalised terms of a softmax over m[0], m[stride], …, m[8·stride]: p[k] =
// exp(m[k·stride] − max), returning their sum.
inline float softmax9_terms(__global const float* m, int stride, float p[9]) {
  float top = m[0];
#pragma unroll
  for (int k = 0; k < 9; ++k) {
    p[k] = m[k * stride];
    top = fmax(top, p[k]);
  }
  float sum = 0.0f;
#pragma unroll
  for (int k = 0; k < 9; ++k) {
    p[k] = exp(p[k] - top);
    sum += p[k];
  }
  return sum;
}

__kernel void convex_upsample(CTENSOR(flow), int flow_ns, CTENSOR(mask), int mask_ns, TENSOR(out), int out_ns,
                              int F, int H, int W, int rate, float scale) {
  const int jx = get_global_id(0), Y = get_global_id(1);
  const int blocks = (F + UP_CHANNELS - 1) / UP_CHANNELS;
  const int n = get_global_id(2) / blocks, c0 = (get_global_id(2) % blocks) * UP_CHANNELS;
  if (jx >= W * rate) return;
  const int x = jx % W, j = jx / W, y = Y / rate, i = Y % rate, X = x * rate + j;
  const int plane = H * W, cell = rate * rate;
  __global const float* m = PTR(mask) + n * mask_ns + (i * rate + j) * plane + y * W + x;
  float p[9];
  const float sum = softmax9_terms(m, cell * plane, p);
  int idx[9];
#pragma unroll
  for (int k = 0; k < 9; ++k) {
    const int yy = y + k / 3 - 1, xx = x + k % 3 - 1;
    const bool inside = yy >= 0 && yy < H && xx >= 0 && xx < W;
    p[k] = inside ? p[k] / sum : 0.0f;
    idx[k] = inside ? yy * W + xx : 0;
  }
  __global const float* f = PTR(flow) + n * flow_ns + c0 * plane;
  const int oplane = plane * cell;
  __global float* o = PTR(out) + n * out_ns + c0 * oplane + Y * W * rate + X;
#pragma unroll
  for (int c = 0; c < UP_CHANNELS; ++c) {
    __global const float* fc = f + min(c, F - 1 - c0) * plane;  // stays inside the tensor
    float acc = 0.0f;
#pragma unroll
    for (int k = 0; k < 9; ++k) acc += p[k] * (scale * fc[idx[k]]);
    if (c0 + c < F) o[c * oplane] = acc;
  }
}

// IGEV's context_upsample: output pixel (Y, X) = Σ_k softmax_k(logits(Y, X)) · scale ·
// disp at the k-th 3×3 neighbour of (⌊Y/r⌋, ⌊X/r⌋) (zero outside), k = (dy+1)·3 + (dx+1):
// the weights live at full resolution, one 9-vector per output pixel. disp (N,1,H,W),
// logits (N,9,rH,rW), out (N,1,rH,rW). Grid: (rW, rH, N).
__kernel void context_upsample(CTENSOR(disp), int disp_ns, CTENSOR(logits), int logits_ns, TENSOR(out), int out_ns,
                               int H, int W, int rate, float scale) {
  const int X = get_global_id(0), Y = get_global_id(1), n = get_global_id(2);
  const int Wo = W * rate, oplane = H * W * rate * rate;
  if (X >= Wo) return;
  const int x = X / rate, y = Y / rate;
  __global const float* m = PTR(logits) + n * logits_ns + Y * Wo + X;
  float p[9];
  const float sum = softmax9_terms(m, oplane, p);
  const float inv = 1.0f / sum;
  __global const float* d = PTR(disp) + n * disp_ns;
  float acc = 0.0f;
#pragma unroll
  for (int k = 0; k < 9; ++k) {
    const int yy = y + k / 3 - 1, xx = x + k % 3 - 1;
    const bool inside = yy >= 0 && yy < H && xx >= 0 && xx < W;
    const float v = d[inside ? yy * W + xx : 0];
    acc += (inside ? scale * v : 0.0f) * (p[k] * inv);
  }
  PTR(out)[n * out_ns + Y * Wo + X] = acc;
}
