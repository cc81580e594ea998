// Kernels written with GCC vector extensions (32-byte vectors: 8 floats or 4 doubles), so one source serves
// both ISAs; the file is compiled with -ffp-contract=fast, so the x86-64-v3 clones use fused multiply-add.
#include "node/dense.hpp"

#include <algorithm>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ILDVS_DENSE_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define ILDVS_DENSE_CLONES
#endif
#define ILDVS_INLINE __attribute__((always_inline)) inline

namespace ildvs::node::dense {
namespace {

template <typename S>
struct Vec {
  typedef S type __attribute__((vector_size(32)));
  static constexpr int lanes = 32 / sizeof(S);
};

template <typename S>
ILDVS_INLINE typename Vec<S>::type load(const S* p) {
  typename Vec<S>::type v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename S>
ILDVS_INLINE void store(S* p, const typename Vec<S>::type& v) {
  std::memcpy(p, &v, sizeof v);
}

// Sum of the lanes as a tree of shuffles (fixed order, so reproducible).
ILDVS_INLINE float hsum(const Vec<float>::type& v) {
  typedef float V4 __attribute__((vector_size(16)));
  const V4 h = __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
  return (h[0] + h[2]) + (h[1] + h[3]);
}
ILDVS_INLINE double hsum(const Vec<double>::type& v) {
  return (v[0] + v[2]) + (v[1] + v[3]);
}

// ROWS rows of W against NB columns of X: dot products along `in`, vectorised, summed across lanes at the
// end. ROWS·NB = 8 independent accumulators keep the FMA units busy despite their latency.
template <typename S, int NB, int ROWS>
ILDVS_INLINE void forward_block(const S* w, const S* b, int rows, int in, const S* x, S* y, int ld_y,
                                bool relu) {
  using V = typename Vec<S>::type;
  constexpr int L = Vec<S>::lanes;
  V acc[ROWS][NB] = {};
  const S* wr[ROWS];
#pragma GCC unroll 16
  for (int r = 0; r < ROWS; ++r)
    wr[r] = w + static_cast<long>(r < rows ? r : 0) * in;  // spare rows repeat row 0
  int k = 0;
  for (; k + L <= in; k += L) {
    V a[ROWS];
#pragma GCC unroll 16
    for (int r = 0; r < ROWS; ++r)
      a[r] = load(wr[r] + k);
#pragma GCC unroll 16
    for (int j = 0; j < NB; ++j) {
      const V xv = load(x + j * in + k);
#pragma GCC unroll 16
      for (int r = 0; r < ROWS; ++r)
        acc[r][j] += a[r] * xv;
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int j = 0; j < NB; ++j) {
      S s = hsum(acc[r][j]);
      for (int kk = k; kk < in; ++kk)
        s += wr[r][kk] * x[j * in + kk];
      if (b) s += b[r];
      y[j * ld_y + r] = relu && s < S(0) ? S(0) : s;  // NaN passes: it must be seen, not hidden
    }
  }
}

template <typename S, int NB, int ROWS>
ILDVS_INLINE void forward_columns(const S* w, const S* b, int out, int in, const S* x, S* y, bool relu) {
  for (int i = 0; i < out; i += ROWS) {
    forward_block<S, NB, ROWS>(w + static_cast<long>(i) * in, b ? b + i : nullptr, std::min(ROWS, out - i),
                               in, x, y + i, out, relu);
  }
}

template <typename S>
ILDVS_INLINE void forward_impl(const S* w, const S* b, int out, int in, const S* x, int batch, S* y,
                               bool relu) {
  for (int b0 = 0; b0 < batch; b0 += 4) {
    const int nb = std::min(4, batch - b0);
    const S* xb = x + b0 * in;
    S* yb = y + b0 * out;
    switch (nb) {
      case 1:
        forward_columns<S, 1, 8>(w, b, out, in, xb, yb, relu);
        break;
      case 2:
        forward_columns<S, 2, 4>(w, b, out, in, xb, yb, relu);
        break;
      case 3:
        forward_columns<S, 3, 2>(w, b, out, in, xb, yb, relu);
        break;
      default:
        forward_columns<S, 4, 2>(w, b, out, in, xb, yb, relu);
        break;
    }
  }
}

// g ← g where mask > 0, else 0 (ReLU's derivative); no-op without a mask.
template <typename S>
ILDVS_INLINE void apply_mask(const S* mask, long n, S* g) {
  if (!mask) return;
  for (long t = 0; t < n; ++t)
    g[t] = mask[t] > S(0) ? g[t] : S(0);
}

// The sums of outer products that backward() and weight_gradient() both are: Y[n, k] = Σ_t s_t[n] · v_t[k]
// for the N rows n of Y and k < width, where v_t is row t of V (rows v_step apart) and s_t[n] = s[t·s_step +
// n·s_stride]; Y's rows are y_step apart. backward(): t runs over W's rows (V = W) and n over the batch's
// columns of D; weight_gradient(): t runs over the samples (V = X) and n over N outputs of D.
template <typename S>
struct OuterSum {
  int terms;
  int width;
  const S* v;
  long v_step;
  const S* s;
  long s_step;
  long s_stride;
  S* y;
  long y_step;
};

// Y[0 … N, k0 : k0 + C·L], C vectors of k at a time.
template <typename S, int N, int C>
ILDVS_INLINE void outer_block(const OuterSum<S>& p, int k0) {
  using V = typename Vec<S>::type;
  constexpr int L = Vec<S>::lanes;
  V acc[N][C] = {};
  for (int t = 0; t < p.terms; ++t) {
    const S* vt = p.v + t * p.v_step + k0;
    V a[C];
#pragma GCC unroll 16
    for (int c = 0; c < C; ++c)
      a[c] = load(vt + c * L);
    const S* st = p.s + t * p.s_step;
#pragma GCC unroll 16
    for (int n = 0; n < N; ++n) {
      const S s = st[n * p.s_stride];
#pragma GCC unroll 16
      for (int c = 0; c < C; ++c)
        acc[n][c] += a[c] * s;
    }
  }
#pragma GCC unroll 16
  for (int n = 0; n < N; ++n) {
#pragma GCC unroll 16
    for (int c = 0; c < C; ++c)
      store(p.y + n * p.y_step + k0 + c * L, acc[n][c]);
  }
}

// All of Y: blocks of CMAX vectors of k, then of 2 (when CMAX > 2), then of 1, then the last k one by one.
template <typename S, int N, int CMAX>
ILDVS_INLINE void outer_sum(const OuterSum<S>& p) {
  constexpr int L = Vec<S>::lanes;
  int k = 0;
  for (; k + CMAX * L <= p.width; k += CMAX * L)
    outer_block<S, N, CMAX>(p, k);
  if constexpr (CMAX > 2) {
    for (; k + 2 * L <= p.width; k += 2 * L)
      outer_block<S, N, 2>(p, k);
  }
  for (; k + L <= p.width; k += L)
    outer_block<S, N, 1>(p, k);
  for (; k < p.width; ++k) {
#pragma GCC unroll 16
    for (int n = 0; n < N; ++n) {
      S s = 0;
      for (int t = 0; t < p.terms; ++t)
        s += p.v[t * p.v_step + k] * p.s[t * p.s_step + n * p.s_stride];
      p.y[n * p.y_step + k] = s;
    }
  }
}

// G[·, b0 : b0 + NB] = Wᵀ·D[·, b0 …]: C = 8 / NB vectors of k per pass, 8 independent accumulators.
template <typename S, int NB>
ILDVS_INLINE void backward_columns(const S* w, int out, int in, const S* d, S* g) {
  constexpr int C = NB == 1 ? 8 : NB == 2 ? 4 : 2;
  outer_sum<S, NB, C>({.terms = out,
                       .width = in,
                       .v = w,
                       .v_step = in,
                       .s = d,
                       .s_step = 1,
                       .s_stride = out,
                       .y = g,
                       .y_step = in});
}

template <typename S>
ILDVS_INLINE void backward_impl(const S* w, int out, int in, const S* d, int batch, const S* mask, S* g) {
  for (int b0 = 0; b0 < batch; b0 += 4) {
    const int nb = std::min(4, batch - b0);
    const S* db = d + b0 * out;
    S* gb = g + b0 * in;
    switch (nb) {
      case 1:
        backward_columns<S, 1>(w, out, in, db, gb);
        break;
      case 2:
        backward_columns<S, 2>(w, out, in, db, gb);
        break;
      case 3:
        backward_columns<S, 3>(w, out, in, db, gb);
        break;
      default:
        backward_columns<S, 4>(w, out, in, db, gb);
        break;
    }
  }
  apply_mask(mask, static_cast<long>(in) * batch, g);
}

// dW[i0 : i0 + R, ·] = Σ_t D[i0 …, t] · X[·, t]ᵀ.
template <typename S, int R>
ILDVS_INLINE void weight_rows(const S* d, int out, const S* x, int in, int n, int i0, S* dw) {
  outer_sum<S, R, 2>({.terms = n,
                      .width = in,
                      .v = x,
                      .v_step = in,
                      .s = d + i0,
                      .s_step = out,
                      .s_stride = 1,
                      .y = dw + static_cast<long>(i0) * in,
                      .y_step = in});
}

template <typename S>
ILDVS_INLINE void weight_gradient_impl(const S* d, int out, const S* x, int in, int n, S* dw, S* db) {
  int i = 0;
  for (; i + 4 <= out; i += 4)
    weight_rows<S, 4>(d, out, x, in, n, i, dw);
  for (; i < out; ++i)
    weight_rows<S, 1>(d, out, x, in, n, i, dw);
  for (int r = 0; r < out; ++r)
    db[r] = 0;
  for (int t = 0; t < n; ++t) {
    for (int r = 0; r < out; ++r)
      db[r] += d[static_cast<long>(t) * out + r];
  }
}

template <typename S>
ILDVS_INLINE void bias_relu(const S* b, int out, int batch, S* y, bool relu) {
  for (int j = 0; j < batch; ++j) {
    S* yj = y + static_cast<long>(j) * out;
    for (int i = 0; i < out; ++i) {
      const S s = yj[i] + b[i];
      yj[i] = relu && s < S(0) ? S(0) : s;
    }
  }
}

// wt·D is forward()'s product (dot products along `out`) with no bias; then the mask.
template <typename S>
ILDVS_INLINE void transposed_backward_impl(const S* wt, int out, int in, const S* d, int batch, const S* mask,
                                           S* g) {
  forward_impl(wt, static_cast<const S*>(nullptr), in, out, d, batch, g, false);
  apply_mask(mask, static_cast<long>(in) * batch, g);
}

}  // namespace

ILDVS_DENSE_CLONES void forward(const float* w, const float* b, int out, int in, const float* x, int batch,
                                float* y, bool relu) noexcept {
  forward_impl(w, b, out, in, x, batch, y, relu);
}
ILDVS_DENSE_CLONES void forward(const double* w, const double* b, int out, int in, const double* x, int batch,
                                double* y, bool relu) noexcept {
  forward_impl(w, b, out, in, x, batch, y, relu);
}
ILDVS_DENSE_CLONES void backward(const float* w, int out, int in, const float* d, int batch,
                                 const float* mask, float* g) noexcept {
  backward_impl(w, out, in, d, batch, mask, g);
}
ILDVS_DENSE_CLONES void backward(const double* w, int out, int in, const double* d, int batch,
                                 const double* mask, double* g) noexcept {
  backward_impl(w, out, in, d, batch, mask, g);
}
ILDVS_DENSE_CLONES void weight_gradient(const float* d, int out, const float* x, int in, int n, float* dw,
                                        float* db) noexcept {
  weight_gradient_impl(d, out, x, in, n, dw, db);
}
ILDVS_DENSE_CLONES void weight_gradient(const double* d, int out, const double* x, int in, int n, double* dw,
                                        double* db) noexcept {
  weight_gradient_impl(d, out, x, in, n, dw, db);
}

ILDVS_DENSE_CLONES void forward_transposed(const float* wt, const float* b, int out, int in, const float* x,
                                           int batch, float* y, bool relu) noexcept {
  // (wt)ᵀ·X is backward()'s product with the roles of in and out exchanged.
  backward_impl(wt, in, out, x, batch, static_cast<const float*>(nullptr), y);
  bias_relu(b, out, batch, y, relu);
}
ILDVS_DENSE_CLONES void forward_transposed(const double* wt, const double* b, int out, int in,
                                           const double* x, int batch, double* y, bool relu) noexcept {
  backward_impl(wt, in, out, x, batch, static_cast<const double*>(nullptr), y);
  bias_relu(b, out, batch, y, relu);
}
ILDVS_DENSE_CLONES void backward_transposed(const float* wt, int out, int in, const float* d, int batch,
                                            const float* mask, float* g) noexcept {
  transposed_backward_impl(wt, out, in, d, batch, mask, g);
}
ILDVS_DENSE_CLONES void backward_transposed(const double* wt, int out, int in, const double* d, int batch,
                                            const double* mask, double* g) noexcept {
  transposed_backward_impl(wt, out, in, d, batch, mask, g);
}

const char* isa() noexcept {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3 (AVX2, FMA)";
#endif
  return "baseline";
}

}  // namespace ildvs::node::dense
