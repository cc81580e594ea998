// The dense-layer kernels of the NODE network, for the small batches it sees: one state at run time, a few
// demonstrations per thread in training. A general matrix product library packs its operands on every call,
// which costs more than the arithmetic at these shapes; these work in place on the storage they are given.
//
// Layouts: W is out × in, row-major (MlpParams); batches are column-major, one sample per column, contiguous.
// On x86-64 each kernel is compiled twice, for x86-64-v3 (AVX2 + FMA) and for the baseline, and the loader
// picks one for the CPU at start-up; results are reproducible on a given machine (fixed summation order), not
// across the two.
#pragma once

namespace ildvs::node::dense {

// Y (out × B) = W·X + b, X (in × B); ReLU applied when `relu`.
void forward(const float* w, const float* b, int out, int in, const float* x, int batch, float* y,
             bool relu) noexcept;
void forward(const double* w, const double* b, int out, int in, const double* x, int batch, double* y,
             bool relu) noexcept;

// G (in × B) = Wᵀ·D, D (out × B); when `mask` (in × B) is given, G is zeroed where mask ≤ 0 (ReLU's
// derivative, from the layer input's post-activation values).
void backward(const float* w, int out, int in, const float* d, int batch, const float* mask,
              float* g) noexcept;
void backward(const double* w, int out, int in, const double* d, int batch, const double* mask,
              double* g) noexcept;

// dW (out × in, row-major) = D·Xᵀ and db = D·1, for D (out × N) and X (in × N): the weight gradients of N
// samples.
void weight_gradient(const float* d, int out, const float* x, int in, int n, float* dw, float* db) noexcept;
void weight_gradient(const double* d, int out, const double* x, int in, int n, double* dw,
                     double* db) noexcept;

// The same products with the weights given transposed (wt: in × out, row-major). For a layer with few inputs
// (the NODE's first, 10 → 256) the dot products along `in` are too short to vectorise; along `out` they are
// not. forward_transposed: Y = (wt)ᵀ·X + b (ReLU when `relu`); backward_transposed: G = wt·D (masked as
// backward()).
void forward_transposed(const float* wt, const float* b, int out, int in, const float* x, int batch, float* y,
                        bool relu) noexcept;
void forward_transposed(const double* wt, const double* b, int out, int in, const double* x, int batch,
                        double* y, bool relu) noexcept;
void backward_transposed(const float* wt, int out, int in, const float* d, int batch, const float* mask,
                         float* g) noexcept;
void backward_transposed(const double* wt, int out, int in, const double* d, int batch, const double* mask,
                         double* g) noexcept;

// Layers with fewer inputs than this take the transposed kernels.
inline constexpr int kTransposedBelowInputs = 32;

// "x86-64-v3 (AVX2, FMA)" or "baseline": the path the kernels take on this CPU.
const char* isa() noexcept;

}  // namespace ildvs::node::dense
