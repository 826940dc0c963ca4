// Instance norm and batch norm with batch statistics: one work-group of NORM_WG
// work-items per channel (and item, for instance norm). Work-item i takes the 16-float
// chunks i, i + NORM_WG, … of each plane as float16 vectors (explicit vectors, since
// PoCL does not vectorise a work-item loop that contains a loop), the plane's last
// plane % 16 elements as scalars.
//
// Statistics use shifted sums: a provisional mean m0 from a sample of the plane, then
// one pass summing d = x − m0 and d², so mean = m0 + dm with dm = Σd/n, and
// var = Σd²/n − dm². The result does not depend on m0 being exact, only its accuracy
// does: the cancellation in var costs a relative ≈ 1e-7·(dm/std)², so m0 must be
// within a few standard deviations of the mean. A one-pass Σx² (m0 = 0) fails when the
// mean is large against the spread; the sample keeps large planes (which outgrow the
// cache) at two reads and one write. The mean is kept as the pair (m0, dm) and outputs
// are ((x − m0) − dm)·scale + shift: x − m0 is exact for nearby values, whereas rounding
// m0 + dm to a float would cost up to half an ulp of the mean, which is much of x − mean
// when the spread is small.
#define NORM_WG 256

// The fused epilogue: these kernels offer none, ReLU (RAFT's encoders) or LeakyReLU 0.01
// (IGEV's BasicConv_IN).
#if ACT == ACT_RELU
#define NORM_ACT(v) fmax((v), 0.0f)
#elif ACT == ACT_LEAKY001
#define NORM_ACT(v) fmax((v), 0.01f * (v))  // = LeakyReLU for a slope below 1
#elif ACT == ACT_NONE
#define NORM_ACT(v) (v)
#else
#error "the norm kernels fuse no activation but ReLU and LeakyReLU 0.01"
#endif

inline float hsum16(float16 v) {
  const float8 a = v.lo + v.hi;
  const float4 b = a.lo + a.hi;
  const float2 c = b.lo + b.hi;
  return c.x + c.y;
}

// The sums of a and b over the work-group, returned to every work-item.
inline float2 group_sum2(float a, float b, __local float* la, __local float* lb) {
  const int lid = get_local_id(0);
  la[lid] = a;
  lb[lid] = b;
  barrier(CLK_LOCAL_MEM_FENCE);
  for (int s = NORM_WG / 2; s > 0; s >>= 1) {
    if (lid < s) {
      la[lid] += la[lid + s];
      lb[lid] += lb[lid + s];
    }
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  const float2 r = (float2)(la[0], lb[0]);
  barrier(CLK_LOCAL_MEM_FENCE);
  return r;
}

// (m0, dm, 1/sqrt(var + eps)) over `items` planes of `plane` elements, `stride` apart.
// m0 is the mean of NORM_WG chunks spread evenly over each plane (of all of a plane of
// at most NORM_WG chunks).
inline float3 plane_stats(__global const float* x, int items, int stride, int plane, float eps,
                          __local float* la, __local float* lb) {
  const int lid = get_local_id(0), chunks = plane / 16;
  const bool sampled = chunks > NORM_WG;
  const int sample = sampled ? (int)(((long)lid * chunks) / NORM_WG) : lid;
  float16 acc = 0.0f;
  float s = 0.0f;
  for (int n = 0; n < items; ++n) {
    __global const float* xn = x + n * stride;
    if (sample < chunks) acc += vload16(sample, xn);
    if (!sampled)
      for (int i = chunks * 16 + lid; i < plane; i += NORM_WG) s += xn[i];
  }
  const float count = (float)items * (float)plane;
  const float m0 = group_sum2(s + hsum16(acc), 0.0f, la, lb).x / (sampled ? items * NORM_WG * 16.0f : count);
  float16 a1 = 0.0f, a2 = 0.0f;
  float d1 = 0.0f, d2 = 0.0f;
  for (int n = 0; n < items; ++n) {
    __global const float* xn = x + n * stride;
    for (int j = lid; j < chunks; j += NORM_WG) {
      const float16 d = vload16(j, xn) - m0;
      a1 += d;
      a2 += d * d;
    }
    for (int i = chunks * 16 + lid; i < plane; i += NORM_WG) {
      const float d = xn[i] - m0;
      d1 += d;
      d2 += d * d;
    }
  }
  const float2 t = group_sum2(d1 + hsum16(a1), d2 + hsum16(a2), la, lb);
  const float dm = t.x / count;
  const float var = fmax(t.y / count - dm * dm, 0.0f);
  return (float3)(m0, dm, 1.0f / sqrt(var + eps));
}

// out = act(((x − m0) − dm)·scale + shift) over the same planes.
inline void plane_apply(__global const float* x, int x_stride, __global float* out, int out_stride, int items,
                        int plane, float3 st, float scale, float shift) {
  const int lid = get_local_id(0), chunks = plane / 16;
  for (int n = 0; n < items; ++n) {
    __global const float* xn = x + n * x_stride;
    __global float* on = out + n * out_stride;
    for (int j = lid; j < chunks; j += NORM_WG)
      vstore16(NORM_ACT(((vload16(j, xn) - st.x) - st.y) * scale + shift), j, on);
    for (int i = chunks * 16 + lid; i < plane; i += NORM_WG) on[i] = NORM_ACT(((xn[i] - st.x) - st.y) * scale + shift);
  }
}

// Instance norm without affine: work-group (c, n) normalises plane c of item n.
__kernel __attribute__((reqd_work_group_size(NORM_WG, 1, 1)))
void instance_norm(CTENSOR(x), int x_ns, TENSOR(out), int out_ns, int plane, float eps) {
  __local float la[NORM_WG], lb[NORM_WG];
  const int c = get_group_id(0), n = get_group_id(1);
  __global const float* xp = PTR(x) + n * x_ns + c * plane;
  const float3 st = plane_stats(xp, 1, 0, plane, eps, la, lb);
  plane_apply(xp, 0, PTR(out) + n * out_ns + c * plane, 0, 1, plane, st, st.z, 0.0f);
}

// Batch norm with the statistics of this batch: work-group c normalises channel c of
// all `items` items, then applies weight[c], bias[c].
__kernel __attribute__((reqd_work_group_size(NORM_WG, 1, 1)))
void batch_norm_batch_stats(CTENSOR(x), int x_ns, CTENSOR(weight), CTENSOR(bias), TENSOR(out), int out_ns,
                            int items, int plane, float eps) {
  __local float la[NORM_WG], lb[NORM_WG];
  const int c = get_group_id(0);
  __global const float* xp = PTR(x) + c * plane;
  const float3 st = plane_stats(xp, items, x_ns, plane, eps, la, lb);
  plane_apply(xp, x_ns, PTR(out) + c * plane, out_ns, items, plane, st, st.z * PTR(weight)[c], PTR(bias)[c]);
}
