// Elementwise maps over (item, batch) grids: work-item (k, n) maps elements 16k … 16k+15
// of item n as one float16 (an item's last run element by element), get_global_id(1)
// running over items, so channel views (batch stride larger than the item) work
// everywhere. PoCL left the one-element-per-work-item form scalar, at 3–7 GB/s where
// copy_items' runs reach ~20 (bidacl selftest --perf).

DEFINE_ACTIVATE(float16)

// The run of work-item (k, n): its first element i0 and how many of the 16 are in the item.
#define RUN_OF(item)                                                  \
  const int i0 = 16 * (int)get_global_id(0), n = get_global_id(1); \
  if (i0 >= item) return;                                             \
  const int count = min(16, item - i0)

// p[0 … n−1] as the first lanes of a vector (zeros after them).
inline __attribute__((always_inline)) float16 load_run(__global const float* p, int n) {
  if (n >= 16) return vload16(0, p);
  float t[16];
  for (int l = 0; l < 16; ++l) t[l] = l < n ? p[l] : 0.0f;
  return vload16(0, t);
}

// out = act(alpha * a + beta * b)
__kernel void axpby(CTENSOR(a), int a_ns, CTENSOR(b), int b_ns, TENSOR(out), int out_ns,
                    int item, float alpha, float beta) {
  RUN_OF(item);
  const float16 v = alpha * load_run(PTR(a) + n * a_ns + i0, count) + beta * load_run(PTR(b) + n * b_ns + i0, count);
  store16(activate_float16(v), PTR(out) + n * out_ns + i0, count);
}

// out = act(alpha * a + beta)
__kernel void affine(CTENSOR(a), int a_ns, TENSOR(out), int out_ns, int item, float alpha,
                     float beta) {
  RUN_OF(item);
  store16(activate_float16(alpha * load_run(PTR(a) + n * a_ns + i0, count) + beta), PTR(out) + n * out_ns + i0,
          count);
}

// out = a * b
__kernel void mul(CTENSOR(a), int a_ns, CTENSOR(b), int b_ns, TENSOR(out), int out_ns, int item) {
  RUN_OF(item);
  store16(load_run(PTR(a) + n * a_ns + i0, count) * load_run(PTR(b) + n * b_ns + i0, count),
          PTR(out) + n * out_ns + i0, count);
}

// The GRU combine: h = (1 - z) * h + z * q, in place on h.
__kernel void gru_combine(TENSOR(h), int h_ns, CTENSOR(z), int z_ns, CTENSOR(q), int q_ns, int item) {
  RUN_OF(item);
  __global float* hp = PTR(h) + n * h_ns + i0;
  const float16 zv = load_run(PTR(z) + n * z_ns + i0, count);
  store16((1.0f - zv) * load_run(hp, count) + zv * load_run(PTR(q) + n * q_ns + i0, count), hp, count);
}

__kernel void fill(TENSOR(out), int out_ns, int item, float value) {
  RUN_OF(item);
  store16((float16)(value), PTR(out) + n * out_ns + i0, count);
}
