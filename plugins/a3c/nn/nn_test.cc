// Finite-difference gradient checks (double precision) for every layer and for whole
// networks unrolled over a rollout, plus the A3C loss, spec parsing and initialisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "a3c/nn/a3c_loss.h"
#include "a3c/nn/layers.h"
#include "a3c/nn/network.h"
#include "a3c/nn/spec.h"
#include "advat/error.h"

namespace advat::a3c::nn {
namespace {

constexpr double kEps = 1e-6;
constexpr double kTol = 1e-6;

// Relative error with a floor, so that gradients that are zero up to rounding compare by
// absolute error instead.
double rel_err(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-3});
}

std::vector<double> uniform(size_t n, Rng& rng, double lo = -1, double hi = 1) {
  std::vector<double> v(n);
  for (auto& x : v) x = rng.uniform(lo, hi);
  return v;
}

// Picks up to k indices of [0, n), all of them if n <= k.
std::vector<size_t> pick(size_t n, size_t k, Rng& rng) {
  std::vector<size_t> idx;
  if (n <= k) {
    for (size_t i = 0; i < n; ++i) idx.push_back(i);
  } else {
    for (size_t i = 0; i < k; ++i) idx.push_back(rng.uniform_int(n));
  }
  return idx;
}

// Glorot init, then non-zero biases so that bias gradients are tested meaningfully.
std::vector<double> random_params(const ParamLayout& layout, Rng& rng) {
  std::vector<double> p(layout.size());
  layout.init(p.data(), rng);
  for (const ParamBlock& b : layout.blocks()) {
    if (!b.is_bias()) continue;
    for (size_t i = 0; i < b.size; ++i) p[b.offset + i] = rng.uniform(-0.3, 0.3);
  }
  return p;
}

// Central difference of f with respect to v[i].
double numeric(std::vector<double>& v, size_t i, const std::function<double()>& f) {
  const double keep = v[i];
  v[i] = keep + kEps;
  const double up = f();
  v[i] = keep - kEps;
  const double down = f();
  v[i] = keep;
  return (up - down) / (2 * kEps);
}

// Five-point stencil, error O(h^4): for smooth functions whose rounding noise would swamp
// a small central-difference step.
double numeric5(std::vector<double>& v, size_t i, const std::function<double()>& f,
                double h = 1e-3) {
  const double keep = v[i];
  double s = 0;
  const double w[4] = {1, -8, 8, -1};
  for (int k = 0; k < 4; ++k) {
    v[i] = keep + (k - 2 + (k >= 2)) * h;
    s += w[k] * f();
  }
  v[i] = keep;
  return s / (12 * h);
}

// L = sum(w .* layer(x)) over n columns; checks dL/dparams and dL/dx. With zero_fraction
// that share of w (= dL/dy) is zero, as behind a maxpool and a ReLU.
void check_layer(Layer<double>& layer, int n, uint64_t seed, double zero_fraction = 0) {
  Rng rng(seed);
  ParamLayout layout;
  layer.declare(layout, "layer");
  std::vector<double> p = random_params(layout, rng);
  std::vector<double> x = uniform(size_t(layer.in_size()) * n, rng);
  std::vector<double> w = uniform(size_t(layer.out_size()) * n, rng);
  for (double& v : w)
    if (rng.uniform(0, 1) < zero_fraction) v = 0;
  std::vector<double> y(w.size()), cache(size_t(layer.cache_size()) * n + 1);
  auto loss = [&] {
    layer.forward(p.data(), x.data(), y.data(), cache.data(), n);
    double s = 0;
    for (size_t i = 0; i < y.size(); ++i) s += w[i] * y[i];
    return s;
  };
  loss();
  std::vector<double> grads(layout.size(), 0.0), dx(x.size());
  std::vector<double> scratch(size_t(layer.scratch_size()) + 1);
  layer.backward(p.data(), x.data(), y.data(), cache.data(), w.data(), dx.data(), grads.data(),
                 scratch.data(), n);
  double worst = 0;
  for (size_t i : pick(p.size(), 400, rng)) {
    const double e = rel_err(grads[i], numeric(p, i, loss));
    worst = std::max(worst, e);
    EXPECT_LT(e, kTol) << layer.kind() << " param " << i;
  }
  for (size_t i : pick(x.size(), 300, rng)) {
    const double e = rel_err(dx[i], numeric(x, i, loss));
    worst = std::max(worst, e);
    EXPECT_LT(e, kTol) << layer.kind() << " input " << i;
  }
  // Accumulation: a second backward adds the same gradient again.
  loss();  // the difference quotients left y and cache at a perturbed point
  std::vector<double> twice = grads;
  layer.backward(p.data(), x.data(), y.data(), cache.data(), w.data(), dx.data(), twice.data(),
                 scratch.data(), n);
  for (size_t i = 0; i < grads.size(); ++i) ASSERT_NEAR(twice[i], 2 * grads[i], 1e-12);
  std::printf("  %s: worst relative error %.2e\n", layer.kind(), worst);
}

TEST(NnLayers, ConvStridePaddingGradients) {
  Conv2d<double> conv({3, 7, 6}, 4, 3, 2, 1);
  EXPECT_EQ(conv.out_shape(), (Shape{4, 4, 3}));
  check_layer(conv, 2, 1);
  Conv2d<double> conv2({2, 6, 6}, 3, 4, 1, 0);
  EXPECT_EQ(conv2.out_shape(), (Shape{3, 3, 3}));
  check_layer(conv2, 3, 2);
}

TEST(NnLayers, DirectConvGradients) {
  // Patches under 64 scalars take the direct loops both ways; 16 or 32 output channels
  // their register-blocked kernels (the 3D encoder's first layer: 5x5x1, 32 channels), other
  // widths the plain loops (ConvStridePaddingGradients above). Longer patches with 16 or 32
  // channels take the direct forward and the GEMM backward. The layers are small: the
  // rounding of a loss summed over thousands of outputs would swamp the difference quotient.
  Conv2d<double> first({1, 4, 7}, 32, 5, 1, 2);  // rows of 7: one block of 6 positions + 1
  ASSERT_TRUE(first.direct_backward());
  check_layer(first, 1, 31);
  check_layer(first, 2, 32, 0.8);  // behind maxpool + ReLU most output gradients are 0
  Conv2d<double> strided({3, 7, 7}, 16, 3, 2, 1);  // the 2D encoder's first layer, onehot
  ASSERT_TRUE(strided.direct_backward());
  check_layer(strided, 2, 33);
  Conv2d<double> unpadded({2, 7, 7}, 16, 4, 1, 0);
  check_layer(unpadded, 1, 34);
  // 72 scalars: backward by GEMMs; forward direct if the channels fill the register blocks.
  EXPECT_FALSE(Conv2d<double>({8, 6, 6}, 4, 3, 1, 1).direct_backward());
  EXPECT_FALSE(Conv2d<double>({8, 6, 6}, 4, 3, 1, 1).direct_forward());
  Conv2d<double> wide({8, 6, 7}, 16, 3, 1, 1);
  EXPECT_TRUE(wide.direct_forward());
  EXPECT_FALSE(wide.direct_backward());
  check_layer(wide, 2, 35, 0.85);  // direct forward, sparse backward
  check_layer(wide, 1, 36);        // direct forward, dense backward
}

TEST(NnLayers, ConvBackwardDoesNotReadTheCache) {
  // A rollout keeps only one step of a conv's cache (backward_uses_cache() is false), so
  // backward must give the same bits with the cache overwritten, on the dense, the sparse
  // and the direct path alike.
  for (Conv2d<float> conv :
       {Conv2d<float>({8, 6, 6}, 4, 3, 1, 1), Conv2d<float>({1, 8, 8}, 32, 5, 1, 2)}) {
    ASSERT_FALSE(conv.backward_uses_cache());
    ParamLayout layout;
    conv.declare(layout, "c");
    Rng rng(21);
    const int n = 3;
    std::vector<float> p(layout.size()), x(size_t(conv.in_size()) * n);
    for (float& v : p) v = float(rng.uniform(-1, 1));
    for (float& v : x) v = float(rng.uniform(-1, 1));
    std::vector<float> y(size_t(conv.out_size()) * n), cache(size_t(conv.cache_size()) * n);
    std::vector<float> scratch(conv.scratch_size());
    conv.forward(p.data(), x.data(), y.data(), cache.data(), n);
    for (const int keep_every : {1, 6}) {  // dense dy, then 5 in 6 zero: the sparse path
      std::vector<float> dy(y.size());
      for (size_t i = 0; i < dy.size(); ++i)
        dy[i] = i % keep_every == 0 ? float(rng.uniform(-1, 1)) : 0.f;
      std::vector<float> g_a(layout.size(), 0.f), g_b(layout.size(), 0.f), dx_a(x.size()),
          dx_b(x.size());
      conv.backward(p.data(), x.data(), y.data(), cache.data(), dy.data(), dx_a.data(), g_a.data(),
                    scratch.data(), n);
      std::vector<float> garbage(cache.size(), std::numeric_limits<float>::quiet_NaN());
      conv.backward(p.data(), x.data(), y.data(), garbage.data(), dy.data(), dx_b.data(),
                    g_b.data(), scratch.data(), n);
      EXPECT_EQ(g_a, g_b) << "every " << keep_every;
      EXPECT_EQ(dx_a, dx_b) << "every " << keep_every;
    }
  }
}

TEST(NnLayers, ConvGradientsWhenOutputGradientsAreSparse) {
  // Patches of 3x3x8 = 72 scalars and 85% zero output gradients take the sparse backward
  // (the 3D encoder's case); the dense one must agree with it on the same layer.
  Conv2d<double> conv({8, 6, 6}, 4, 3, 1, 1);
  check_layer(conv, 2, 11, 0.85);
  check_layer(conv, 2, 12, 0.0);
  Conv2d<double> strided({8, 9, 9}, 5, 4, 2, 1);
  check_layer(strided, 2, 13, 0.9);
  // Kernel rows of 5x32 = 160 scalars: register blocks of 6 and 4 lanes, as in the 3D
  // encoder's second conv.
  Conv2d<double> deep({32, 5, 6}, 16, 5, 1, 1);
  check_layer(deep, 2, 15, 0.9);

  ParamLayout layout;
  conv.declare(layout, "c");
  Rng rng(14);
  const int n = 2;
  std::vector<double> p = random_params(layout, rng), x = uniform(size_t(conv.in_size()) * n, rng);
  std::vector<double> y(size_t(conv.out_size()) * n), cache(size_t(conv.cache_size()) * n);
  std::vector<double> scratch(conv.scratch_size());
  conv.forward(p.data(), x.data(), y.data(), cache.data(), n);
  std::vector<double> sparse_dy = uniform(y.size(), rng), dense_dy = sparse_dy;
  for (size_t i = 0; i < sparse_dy.size(); ++i)
    if (i % 5 != 0) sparse_dy[i] = 0;  // 80% zeros: sparse path
  std::vector<double> g_sparse(layout.size(), 0.0), dx_sparse(x.size());
  conv.backward(p.data(), x.data(), y.data(), cache.data(), sparse_dy.data(), dx_sparse.data(),
                g_sparse.data(), scratch.data(), n);
  // The same gradients by the dense path, by linearity: dy plus a small dense part, and the
  // small part alone, both go dense; their difference is dy's gradient.
  std::vector<double> tiny(y.size(), 1e-3);
  for (size_t i = 0; i < y.size(); ++i) dense_dy[i] = sparse_dy[i] + tiny[i];
  std::vector<double> g_dense(layout.size(), 0.0), dx_dense(x.size());
  std::vector<double> g_tiny(layout.size(), 0.0), dx_tiny(x.size());
  conv.backward(p.data(), x.data(), y.data(), cache.data(), dense_dy.data(), dx_dense.data(),
                g_dense.data(), scratch.data(), n);
  conv.backward(p.data(), x.data(), y.data(), cache.data(), tiny.data(), dx_tiny.data(),
                g_tiny.data(), scratch.data(), n);
  for (size_t i = 0; i < g_sparse.size(); ++i)
    ASSERT_NEAR(g_sparse[i], g_dense[i] - g_tiny[i], 1e-12) << "param " << i;
  for (size_t i = 0; i < dx_sparse.size(); ++i)
    ASSERT_NEAR(dx_sparse[i], dx_dense[i] - dx_tiny[i], 1e-12) << "input " << i;
}

TEST(NnLayers, DenseConvBackwardGoesChunkByChunk) {
  // 32x32 outputs per image: each image is its own chunk of the dense backward, so a batch
  // of 3 must give what three batches of 1 give (dW summed, dx image by image).
  Conv2d<double> conv({8, 32, 32}, 4, 3, 1, 1);
  ASSERT_FALSE(conv.direct_backward());
  ASSERT_EQ(conv.dense_chunk(), 2);
  ParamLayout layout;
  conv.declare(layout, "c");
  Rng rng(16);
  const int n = 3, in = conv.in_size(), out = conv.out_size();
  std::vector<double> p = random_params(layout, rng), x = uniform(size_t(in) * n, rng);
  std::vector<double> y(size_t(out) * n), cache(size_t(conv.cache_size()) * n);
  std::vector<double> scratch(conv.scratch_size());
  conv.forward(p.data(), x.data(), y.data(), cache.data(), n);
  const std::vector<double> dy = uniform(y.size(), rng);  // dense: the GEMM path
  std::vector<double> g_batch(layout.size(), 0.0), dx_batch(x.size());
  conv.backward(p.data(), x.data(), y.data(), cache.data(), dy.data(), dx_batch.data(),
                g_batch.data(), scratch.data(), n);
  std::vector<double> g_each(layout.size(), 0.0), dx_each(x.size());
  for (int j = 0; j < n; ++j)
    conv.backward(p.data(), x.data() + size_t(j) * in, y.data() + size_t(j) * out, cache.data(),
                  dy.data() + size_t(j) * out, dx_each.data() + size_t(j) * in, g_each.data(),
                  scratch.data(), 1);
  for (size_t i = 0; i < g_batch.size(); ++i)
    ASSERT_NEAR(g_batch[i], g_each[i], 1e-9) << "param " << i;
  for (size_t i = 0; i < dx_batch.size(); ++i)
    ASSERT_NEAR(dx_batch[i], dx_each[i], 1e-12) << "input " << i;
}

TEST(NnLayers, ConvMatchesTheTextbookSum) {
  // Every forward path against the textbook sum, input and output HWC: direct plain loops
  // (3 channels), direct register-blocked kernels (16 and 32 channels, short and long
  // patches), im2col + GEMM (4 channels, patch 8x3x3 = 72).
  struct Case {
    Shape in;
    int out_ch, k, stride, pad;
  };
  for (const Case& c :
       {Case{{2, 5, 5}, 3, 3, 2, 1}, Case{{1, 11, 10}, 32, 5, 1, 2}, Case{{3, 9, 8}, 16, 3, 2, 1},
        Case{{8, 6, 7}, 4, 3, 1, 1}, Case{{8, 9, 8}, 32, 4, 1, 1}}) {
    Conv2d<double> conv(c.in, c.out_ch, c.k, c.stride, c.pad);
    ParamLayout layout;
    conv.declare(layout, "c");
    Rng rng(3);
    std::vector<double> p = random_params(layout, rng), x = uniform(c.in.size(), rng);
    std::vector<double> y(conv.out_size()), cache(conv.cache_size());
    conv.forward(p.data(), x.data(), y.data(), cache.data(), 1);
    const ParamBlock& wb = layout.blocks()[0];
    const ParamBlock& bb = layout.blocks()[1];
    const Shape out = conv.out_shape();
    double worst = 0;
    for (int co = 0; co < c.out_ch; ++co) {
      for (int oy = 0; oy < out.h; ++oy) {
        for (int ox = 0; ox < out.w; ++ox) {
          double s = p[bb.offset + co];
          for (int ky = 0; ky < c.k; ++ky) {
            for (int kx = 0; kx < c.k; ++kx) {
              const int iy = oy * c.stride - c.pad + ky, ix = ox * c.stride - c.pad + kx;
              if (iy < 0 || iy >= c.in.h || ix < 0 || ix >= c.in.w) continue;
              for (int ci = 0; ci < c.in.c; ++ci) {
                const int k = (ky * c.k + kx) * c.in.c + ci;
                s += p[wb.offset + size_t(k) * c.out_ch + co] * x[(iy * c.in.w + ix) * c.in.c + ci];
              }
            }
          }
          worst = std::max(worst, std::abs(y[(oy * out.w + ox) * c.out_ch + co] - s));
        }
      }
    }
    EXPECT_LT(worst, 1e-12) << "in " << c.in.c << "x" << c.in.h << "x" << c.in.w << ", " << c.out_ch
                            << " channels, direct " << conv.direct_forward();
  }
}

TEST(NnLayers, MaxPoolGradients) {
  MaxPool2d<double> pool({3, 7, 6}, 2, 2);
  EXPECT_EQ(pool.out_shape(), (Shape{3, 3, 3}));  // floor, as PyTorch
  check_layer(pool, 2, 4);
  MaxPool2d<double> pool3({2, 7, 7}, 3, 2);
  EXPECT_EQ(pool3.out_shape(), (Shape{2, 3, 3}));
  check_layer(pool3, 2, 5);
  // Windows that tile the input exactly (backward writes dx without a zero fill) and
  // windows with gaps between them.
  MaxPool2d<double> tiles({5, 6, 8}, 2, 2);
  check_layer(tiles, 3, 15);
  MaxPool2d<double> gaps({3, 8, 8}, 2, 3);
  EXPECT_EQ(gaps.out_shape(), (Shape{3, 3, 3}));
  check_layer(gaps, 2, 16);
}

TEST(NnLayers, MaxPoolGradientGoesToTheFirstOfTiedMaxima) {
  // 70 channels: more than one 64-channel chunk of the backward pass. A constant input ties
  // every window; forward keeps the first element, so only it gets the gradient.
  const Shape in{70, 4, 4};
  MaxPool2d<double> pool(in, 2, 2);
  std::vector<double> x(in.size(), 0.5), y(pool.out_size()), dx(in.size(), -1.0);
  std::vector<double> dy(pool.out_size()), cache(pool.cache_size());
  for (size_t i = 0; i < dy.size(); ++i) dy[i] = 1.0 + double(i);
  pool.forward(nullptr, x.data(), y.data(), cache.data(), 1);
  pool.backward(nullptr, x.data(), y.data(), cache.data(), dy.data(), dx.data(), nullptr, nullptr,
                1);
  for (int iy = 0; iy < in.h; ++iy)
    for (int ix = 0; ix < in.w; ++ix)
      for (int c = 0; c < in.c; ++c) {
        const double got = dx[(size_t(iy) * in.w + ix) * in.c + c];
        const bool first = iy % 2 == 0 && ix % 2 == 0;
        const double want = first ? dy[(size_t(iy / 2) * 2 + ix / 2) * in.c + c] : 0.0;
        ASSERT_EQ(got, want) << "y " << iy << " x " << ix << " channel " << c;
      }
  MaxPool2d<double> wide({70, 5, 4}, 2, 2);
  check_layer(wide, 2, 7);
}

TEST(NnLayers, ReluGradients) {
  Relu<double> relu({20, 1, 1});
  check_layer(relu, 3, 6);
}

TEST(NnLayers, LinearGradients) {
  Linear<double> fc(7, 5);
  check_layer(fc, 1, 7);
  check_layer(fc, 4, 8);
}

TEST(NnLayers, LstmBpttGradients) {
  const int I = 5, H = 4, T = 6;
  LstmCell<double> lstm(I, H);
  ParamLayout layout;
  lstm.declare(layout, "lstm");
  Rng rng(9);
  std::vector<double> p = random_params(layout, rng);
  std::vector<double> x = uniform(size_t(I) * T, rng), w = uniform(size_t(H) * T, rng);
  const std::vector<double> h0 = uniform(H, rng), c0 = uniform(H, rng);
  std::vector<double> xh(size_t(I + H) * T), cs(size_t(H) * (T + 1)), gates(size_t(4) * H * T),
      tc(size_t(H) * T), h(size_t(H) * T);
  auto loss = [&] {
    std::copy(c0.begin(), c0.end(), cs.begin());
    double s = 0;
    for (int t = 0; t < T; ++t) {
      double* col = xh.data() + size_t(t) * (I + H);
      std::copy(x.begin() + t * I, x.begin() + (t + 1) * I, col);
      const double* hp = t == 0 ? h0.data() : h.data() + size_t(t - 1) * H;
      std::copy(hp, hp + H, col + I);
      lstm.forward(p.data(), col, cs.data() + size_t(t) * H, gates.data() + size_t(t) * 4 * H,
                   cs.data() + size_t(t + 1) * H, tc.data() + size_t(t) * H,
                   h.data() + size_t(t) * H);
      for (int j = 0; j < H; ++j) s += w[t * H + j] * h[t * H + j];
    }
    return s;
  };
  loss();
  std::vector<double> grads(layout.size(), 0.0), dx(x.size()), dz(size_t(4) * H * T + 2 * H);
  lstm.backward(p.data(), T, xh.data(), cs.data(), gates.data(), tc.data(), w.data(), dz.data(),
                dx.data(), grads.data());
  for (size_t i : pick(p.size(), 400, rng)) {
    EXPECT_LT(rel_err(grads[i], numeric(p, i, loss)), kTol) << "param " << i;
  }
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_LT(rel_err(dx[i], numeric(x, i, loss)), kTol) << "input " << i;
  }
}

TEST(NnLayers, SoftmaxHeadGradients) {
  Rng rng(10);
  std::vector<double> z = uniform(5, rng, -2, 2);
  double lp[5], grad[5];
  log_softmax(z.data(), 5, lp);
  double sum = 0;
  for (double v : lp) sum += std::exp(v);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  softmax_entropy(z.data(), 5, grad);
  for (size_t a = 0; a < 5; ++a) {
    auto h = [&] { return softmax_entropy<double>(z.data(), 5, nullptr); };
    EXPECT_LT(rel_err(grad[a], numeric(z, a, h)), kTol);
    // d log p_2 / dz_a = [a == 2] - p_a.
    auto lp2 = [&] {
      double out[5];
      log_softmax(z.data(), 5, out);
      return out[2];
    };
    EXPECT_LT(rel_err((a == 2) - std::exp(lp[a]), numeric(z, a, lp2)), kTol);
  }
  // Uniform logits: maximal entropy log(n).
  const double flat[4] = {0.3, 0.3, 0.3, 0.3};
  EXPECT_NEAR(softmax_entropy<double>(flat, 4, nullptr), std::log(4.0), 1e-12);
  EXPECT_EQ(argmax_action(z.data(), 5), int(std::max_element(z.begin(), z.end()) - z.begin()));
}

TEST(NnLayers, SampleActionFollowsSoftmax) {
  const double logits[3] = {0.0, std::log(2.0), std::log(7.0)};  // p = 0.1, 0.2, 0.7
  Rng rng(11);
  int count[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) ++count[sample_action(logits, 3, rng)];
  EXPECT_NEAR(count[0] / 20000.0, 0.1, 0.01);
  EXPECT_NEAR(count[1] / 20000.0, 0.2, 0.01);
  EXPECT_NEAR(count[2] / 20000.0, 0.7, 0.01);
}

// ---------------------------------------------------------------------------------------
// Whole networks

NetSpec spec_file(const std::string& name) {
  return NetSpec::load_file("plugins/a3c/nn/specs/" + name);
}

// A rollout of T steps with a loss that uses every head: sum_t c_t * -log pi(a_t) -
// 0.01 H_t + beta_t V_t + gamma_t trp_t, from a fixed non-zero carried LSTM state.
struct NetCase {
  NetCase(const Network<double>& net, int steps, uint64_t seed) : io(net.io()), T(steps) {
    Rng rng(seed);
    params = random_params(net.layout(), rng);
    const size_t obs = io.observation.size();
    tracker_aware = net.tracker_aware();
    own = uniform(obs * T, rng, 0, 4);
    if (tracker_aware) tracker = uniform(obs * T, rng, 0, 4);
    for (int t = 0; t < T; ++t) {
      actions.push_back(int(rng.uniform_int(uint64_t(io.num_actions))));
      tracker_actions.push_back(
          tracker_aware ? int(rng.uniform_int(uint64_t(io.tracker_num_actions))) : -1);
    }
    c = uniform(T, rng);
    beta = uniform(T, rng);
    gamma = uniform(T, rng);
    start = net.make_state();
    for (int i = 0; i < start.h.size(); ++i) {
      start.h[i] = rng.uniform(-0.5, 0.5);
      start.c[i] = rng.uniform(-0.5, 0.5);
    }
  }

  // Runs the rollout into ro; with grads also sets the output gradients and backprops.
  template <typename S>
  S run(const Network<S>& net, const std::vector<S>& p, Rollout<S>& ro, S* grads) const {
    LstmState<S> st{start.h.cast<S>(), start.c.cast<S>()};
    ro.clear();
    const size_t obs = io.observation.size();
    std::vector<S> o(obs), tr(obs);
    S loss = 0;
    for (int t = 0; t < T; ++t) {
      StepInput<S> in;
      std::copy(own.begin() + t * obs, own.begin() + (t + 1) * obs, o.begin());
      in.observation = o.data();
      if (tracker_aware) {
        std::copy(tracker.begin() + t * obs, tracker.begin() + (t + 1) * obs, tr.begin());
        in.tracker_observation = tr.data();
        in.tracker_action = tracker_actions[t];
      }
      StepOutput<S> out = net.step(p.data(), in, st, ro);
      const int A = io.num_actions;
      S lp[kMaxActions], dh[kMaxActions];
      log_softmax(out.logits, A, lp);
      const S h = softmax_entropy(out.logits, A, dh);
      loss +=
          -S(c[t]) * lp[actions[t]] - S(0.01) * h + S(beta[t]) * out.value + S(gamma[t]) * out.trp;
      for (int a = 0; a < A; ++a) {
        ro.d_logits()[t * A + a] =
            S(c[t]) * (std::exp(lp[a]) - S(a == actions[t])) - S(0.01) * dh[a];
      }
      ro.d_values()[t] = S(beta[t]);
      ro.d_trp()[t] = S(gamma[t]);
    }
    if (grads != nullptr)
      net.backward(p.data(), ro, ro.d_logits(), ro.d_values(), ro.d_trp(), grads);
    return loss;
  }

  NetIo io;
  bool tracker_aware = false;
  int T;
  std::vector<double> params, own, tracker, c, beta, gamma;
  std::vector<int> actions, tracker_actions;
  LstmState<double> start;
};

// Compares an analytic derivative with differences of f(s) = loss at offset s along some
// direction: central first; if that misses, second-order one-sided stencils on each side.
// A ReLU or max kink within the step makes the central difference wrong but leaves the
// other side's stencil exact, and the analytic gradient (the derivative of the active
// piece) must match that side. Returns the error and whether a one-sided stencil was used.
std::pair<double, bool> compare(double analytic, const std::function<double(double)>& f, double h,
                                double* numeric_out) {
  const double fp = f(h), fm = f(-h);
  const double central = (fp - fm) / (2 * h);
  *numeric_out = central;
  const double e = rel_err(analytic, central);
  if (e < kTol) return {e, false};
  const double f0 = f(0), fp2 = f(2 * h), fm2 = f(-2 * h);
  const double right = (-3 * f0 + 4 * fp - fp2) / (2 * h);
  const double left = (3 * f0 - 4 * fm + fm2) / (2 * h);
  const double er = rel_err(analytic, right), el = rel_err(analytic, left);
  *numeric_out = er < el ? right : left;
  return {std::min(er, el), true};
}

// Analytic gradients against differences (h = 1e-5, double) at `per_block` random
// coordinates of every parameter block, plus one random unit direction per block (the
// directional derivative checks the whole block's gradient at once). Rounding makes the
// differences accurate to about 1e-10 absolute, hence the 1e-3 floor in rel_err.
void check_network(const NetSpec& spec, const NetIo& io, int T, int per_block, uint64_t seed) {
  constexpr double kStep = 1e-5;
  Network<double> net(spec, io);
  NetCase cs(net, T, seed);
  Rollout<double> ro = net.make_rollout(T);
  std::vector<double> grads(net.num_params(), 0.0);
  cs.run(net, cs.params, ro, grads.data());
  std::vector<double>& p = cs.params;
  auto loss = [&] { return cs.run(net, p, ro, static_cast<double*>(nullptr)); };
  Rng rng(seed + 100);
  double worst = 0;
  int checked = 0, one_sided = 0;
  auto record = [&](const std::string& what, double analytic, std::pair<double, bool> r,
                    double num) {
    worst = std::max(worst, r.first);
    ++checked;
    one_sided += r.second;
    EXPECT_LT(r.first, kTol) << what << ": analytic " << analytic << " numeric " << num;
  };
  for (const ParamBlock& b : net.layout().blocks()) {
    for (size_t k : pick(b.size, per_block, rng)) {
      const size_t i = b.offset + k;
      const double keep = p[i];
      auto f = [&](double s) {
        p[i] = keep + s;
        const double l = loss();
        p[i] = keep;
        return l;
      };
      double num = 0;
      const auto r = compare(grads[i], f, kStep, &num);
      record(b.name + "[" + std::to_string(k) + "]", grads[i], r, num);
    }
    std::vector<double> dir(b.size);
    double norm = 0, analytic = 0;
    for (double& d : dir) {
      d = rng.uniform(-1, 1);
      norm += d * d;
    }
    for (size_t k = 0; k < b.size; ++k) {
      dir[k] /= std::sqrt(norm);
      analytic += dir[k] * grads[b.offset + k];
    }
    auto along = [&](double s) {
      std::vector<double> keep(p.begin() + b.offset, p.begin() + b.offset + b.size);
      for (size_t k = 0; k < b.size; ++k) p[b.offset + k] += s * dir[k];
      const double l = loss();
      std::copy(keep.begin(), keep.end(), p.begin() + b.offset);
      return l;
    };
    double num = 0;
    const auto r = compare(analytic, along, kStep, &num);
    record(b.name + " along a random direction", analytic, r, num);
  }
  EXPECT_LE(one_sided, checked / 4) << "suspiciously many checks needed a one-sided stencil";
  std::printf("  %d checks over %zu blocks (%d one-sided at a kink): worst relative error %.2e\n",
              checked, net.layout().blocks().size(), one_sided, worst);
}

TEST(NnNetwork, Tracker2dGradientsOver20Steps) {
  check_network(spec_file("tracker_2d.yaml"), {{1, 13, 13}, 4}, 20, 30, 21);
}

TEST(NnNetwork, Tracker2dNoFcGradientsOver20Steps) {
  check_network(spec_file("tracker_2d_nofc.yaml"), {{1, 13, 13}, 4}, 20, 30, 22);
}

TEST(NnNetwork, TrackerAwareTargetWithTrpGradientsOver20Steps) {
  const NetIo io{{1, 13, 13}, 4, 4};
  Network<double> net(spec_file("target_2d.yaml"), io);
  ASSERT_TRUE(net.tracker_aware());
  ASSERT_TRUE(net.has_trp());
  check_network(spec_file("target_2d.yaml"), io, 20, 25, 23);
}

TEST(NnNetwork, Tracker3dGradientsOnSmallInput) {
  // The 3D spec on 24x24 (24 -> 12 -> 5 -> 2 -> 1) keeps every layer kind but runs fast.
  Network<double> net(spec_file("tracker_3d.yaml"), {{1, 24, 24}, 7});
  EXPECT_EQ(net.feature_size(), 64);
  check_network(spec_file("tracker_3d.yaml"), {{1, 24, 24}, 7}, 20, 12, 24);
}

TEST(NnNetwork, MultiChannelInputWithoutLstmGradients) {
  // CHW -> HWC input conversion, maxpool in the encoder, a body, no LSTM.
  const NetSpec spec = NetSpec::parse(
      "encoder: [{conv: 4, kernel: 3, padding: 1}, maxpool, relu]\n"
      "body: [{fc: 8}, relu]\ntrp: true\n",
      "inline");
  Network<double> net(spec, {{3, 6, 6}, 3});
  EXPECT_FALSE(net.has_lstm());
  check_network(spec, {{3, 6, 6}, 3}, 5, 40, 25);
}

size_t sum_blocks(const ParamLayout& layout) {
  size_t n = 0;
  for (const auto& b : layout.blocks()) n += b.size;
  return n;
}

TEST(NnNetwork, ShapesFromSpecs) {
  Network<float> nofc(spec_file("tracker_2d_nofc.yaml"), {{1, 13, 13}, 4});
  EXPECT_EQ(nofc.feature_size(), 512);  // 13x13 -> 7x7 -> 4x4x32
  EXPECT_EQ(nofc.lstm_input_size(), 512);

  Network<float> tracker(spec_file("tracker_2d.yaml"), {{1, 13, 13}, 4});
  EXPECT_EQ(tracker.feature_size(), 256);
  const size_t conv = (16 * 9 + 16) + (32 * 144 + 32);
  const size_t lstm = 4 * 128 * (256 + 128) + 4 * 128;
  EXPECT_EQ(sum_blocks(tracker.layout()), conv + (512 * 256 + 256) + lstm + (128 * 4 + 4) + 129);

  // Tracker-aware: ONE copy of the conv weights serves both observations.
  Network<float> target(spec_file("target_2d.yaml"), {{1, 13, 13}, 4, 4});
  EXPECT_EQ(target.feature_size(), 512);
  EXPECT_EQ(sum_blocks(target.layout()),
            conv + (1024 * 256 + 256) + (4 * 256 + 256) + lstm + (128 * 4 + 4) + 129 + 129);

  Network<float> t3d(spec_file("tracker_3d.yaml"), {{1, 80, 80}, 7});
  EXPECT_EQ(t3d.feature_size(), 1024);  // 80 -> 40 -> 19 -> 9 -> 4, x64
  EXPECT_EQ(t3d.lstm_input_size(), 1024);
  for (const auto& b : t3d.layout().blocks()) EXPECT_EQ(b.offset % ParamLayout::kAlign, 0u);
}

TEST(NnNetwork, InitIsDeterministicGlorotWithZeroBiases) {
  Network<float> net(spec_file("target_2d.yaml"), {{1, 13, 13}, 4, 4});
  Network<double> netd(spec_file("target_2d.yaml"), {{1, 13, 13}, 4, 4});
  std::vector<float> a(net.num_params()), b(net.num_params()), c(net.num_params());
  std::vector<double> d(net.num_params());
  Rng r1(5), r2(5), r3(6), r4(5);
  net.init_params(a.data(), r1);
  net.init_params(b.data(), r2);
  net.init_params(c.data(), r3);
  netd.init_params(d.data(), r4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], float(d[i]));
  for (const ParamBlock& blk : net.layout().blocks()) {
    const double limit = std::sqrt(6.0 / (blk.fan_in + blk.fan_out));
    double max_abs = 0;
    for (size_t i = 0; i < blk.size; ++i)
      max_abs = std::max(max_abs, double(std::abs(a[blk.offset + i])));
    if (blk.is_bias()) {
      EXPECT_EQ(max_abs, 0.0) << blk.name;
    } else {
      EXPECT_LE(max_abs, limit) << blk.name;
      EXPECT_GT(max_abs, 0.8 * limit) << blk.name;  // really spread over the range
    }
  }
}

TEST(NnNetwork, StepInferAndFloatAgree) {
  const NetSpec spec = spec_file("target_2d.yaml");
  Network<double> netd(spec, {{1, 13, 13}, 4, 4});
  Network<float> netf(spec, {{1, 13, 13}, 4, 4});
  NetCase cs(netd, 3, 31);
  std::vector<float> pf(cs.params.begin(), cs.params.end());
  Rollout<double> ro = netd.make_rollout(3), scratch = netd.make_rollout(1);
  Rollout<float> rof = netf.make_rollout(1);
  LstmState<double> s1 = cs.start, s2 = cs.start;
  LstmState<float> s3 = netf.make_state();
  s3.h = cs.start.h.cast<float>();
  s3.c = cs.start.c.cast<float>();
  for (int t = 0; t < 3; ++t) {
    std::vector<float> own(cs.own.begin() + t * 169, cs.own.begin() + (t + 1) * 169);
    std::vector<float> trk(cs.tracker.begin() + t * 169, cs.tracker.begin() + (t + 1) * 169);
    StepInput<double> in{cs.own.data() + t * 169, cs.tracker.data() + t * 169,
                         cs.tracker_actions[t]};
    StepInput<float> inf{own.data(), trk.data(), cs.tracker_actions[t]};
    const StepOutput<double> a = netd.step(cs.params.data(), in, s1, ro);
    const StepOutput<double> b = netd.infer(cs.params.data(), in, s2, scratch);
    const StepOutput<float> f = netf.infer(pf.data(), inf, s3, rof);
    EXPECT_EQ(scratch.size(), 0);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.trp, b.trp);
    EXPECT_NEAR(f.value, a.value, 1e-4);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(a.logits[k], b.logits[k]);
      EXPECT_NEAR(f.logits[k], a.logits[k], 1e-4);
    }
  }
  EXPECT_EQ(ro.size(), 3);
  EXPECT_EQ(s1.h, s2.h);
  EXPECT_THROW(netd.step(cs.params.data(), {cs.own.data(), cs.tracker.data(), 0}, s1, ro),
               std::length_error);
  // The tracker's action matters (it is added before the LSTM).
  LstmState<double> s4 = cs.start, s5 = cs.start;
  const double v0 =
      netd.infer(cs.params.data(), {cs.own.data(), cs.tracker.data(), 0}, s4, scratch).value;
  const double v1 =
      netd.infer(cs.params.data(), {cs.own.data(), cs.tracker.data(), 1}, s5, scratch).value;
  EXPECT_NE(v0, v1);
}

TEST(NnNetwork, InferKeepsNoMaxpoolIndicesAndAgreesWithStep) {
  // infer skips what only backward needs (the maxpool indices); outputs stay bit-equal.
  const NetIo io{{1, 24, 24}, 7, 7};
  Network<double> net(spec_file("target_3d.yaml"), io);
  NetCase cs(net, 3, 52);
  Rollout<double> ro = net.make_rollout(3), scratch = net.make_rollout(1);
  LstmState<double> s1 = cs.start, s2 = cs.start;
  for (int t = 0; t < 3; ++t) {
    const size_t obs = io.observation.size();
    StepInput<double> in{cs.own.data() + t * obs, cs.tracker.data() + t * obs,
                         cs.tracker_actions[t]};
    const StepOutput<double> a = net.step(cs.params.data(), in, s1, ro);
    const StepOutput<double> b = net.infer(cs.params.data(), in, s2, scratch);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.trp, b.trp);
    for (int k = 0; k < 7; ++k) EXPECT_EQ(a.logits[k], b.logits[k]);
  }
  EXPECT_EQ(s1.h, s2.h);
  EXPECT_EQ(s1.c, s2.c);
}

TEST(NnNetwork, LayerCostsNameEveryLayerWithItsProducts) {
  Network<float> net(spec_file("target_3d.yaml"), {{1, 80, 80}, 7, 7});
  const std::vector<LayerCost> rows = net.layer_costs(20);
  ASSERT_EQ(rows.size(), 12u + 2 + 1 + 1 + 1);  // encoder, body, tracker action, lstm, heads
  EXPECT_EQ(rows[3].name, "encoder.3.conv");
  // conv2 on 40x40x32: 1444 positions, 5x5x32 patches; both observations per step.
  ASSERT_EQ(rows[3].forward.size(), 1u);
  EXPECT_EQ(rows[3].forward[0].m, 32);
  EXPECT_EQ(rows[3].forward[0].n, 2 * 1444);
  EXPECT_EQ(rows[3].forward[0].k, 800);
  ASSERT_EQ(rows[3].backward.size(), 2u);  // dW and d_col over 2 x 20 images
  EXPECT_EQ(rows[3].backward[0].k, 40 * 1444);
  EXPECT_EQ(rows[3].backward[1].m, 800);
  EXPECT_EQ(rows[0].backward.size(), 1u);  // the first layer needs no input gradient
  EXPECT_TRUE(rows[1].forward.empty());    // maxpool: no product
  EXPECT_EQ(rows[15].name, "lstm");
  EXPECT_EQ(rows[15].backward.size(), 19u + 2);  // 19 recurrent products, dW, dx
  EXPECT_EQ(rows[16].name, "heads");
  EXPECT_EQ(rows[16].forward.size(), 3u);  // policy, value, trp
}

TEST(NnNetwork, ProfiledRolloutGivesTheSameBitsAndTimesEveryLayer) {
  // Timing the layers must not change what they compute.
  const NetIo io{{1, 13, 13}, 4, 4};
  Network<double> net(spec_file("target_2d.yaml"), io);
  NetCase cs(net, 6, 51);
  Rollout<double> ro = net.make_rollout(6);
  // Aligned like the trainer's gradients: Eigen's summation order depends on alignment.
  AlignedVec<double> plain(net.num_params(), 0.0), timed(net.num_params(), 0.0);
  cs.run(net, cs.params, ro, plain.data());
  LayerTimes times;
  ro.set_profile(&times);
  cs.run(net, cs.params, ro, timed.data());
  ro.set_profile(nullptr);
  EXPECT_EQ(plain, timed);
  const size_t rows = net.layer_costs(6).size();
  ASSERT_EQ(times.forward.size(), rows);
  ASSERT_EQ(times.backward.size(), rows);
  for (size_t i = 0; i < rows; ++i) {
    EXPECT_GE(times.forward[i], 0.0) << i;
    EXPECT_GE(times.backward[i], 0.0) << i;
  }
  double total = 0;
  for (size_t i = 0; i < rows; ++i) total += times.forward[i] + times.backward[i];
  EXPECT_GT(total, 0.0);
}

// ---------------------------------------------------------------------------------------
// A3C loss

TEST(NnA3cLoss, HandComputedOneStep) {
  const double logits[2] = {0.0, 0.0};
  const int action = 1;
  const double value = 0.25, reward = 1.0, trp = 0.5, trp_target = 0.0;
  double dl[2], dv, dt;
  A3cLossConfig cfg;  // gamma 0.9
  const A3cLossTerms l = a3c_loss<double>(cfg, 1, 2, logits, &action, &value, &reward, 2.0, &trp,
                                          &trp_target, dl, &dv, &dt);
  const double ret = 1.0 + 0.9 * 2.0, adv = ret - value;  // gae = delta = adv here
  EXPECT_NEAR(l.value_loss, 0.5 * adv * adv, 1e-12);
  EXPECT_NEAR(l.entropy, std::log(2.0), 1e-12);
  EXPECT_NEAR(l.policy_loss, -std::log(0.5) * adv - 0.01 * std::log(2.0), 1e-12);
  EXPECT_NEAR(l.trp_loss, 0.5, 1e-12);
  EXPECT_NEAR(l.total, l.policy_loss + 0.5 * l.value_loss + 0.5, 1e-12);
  EXPECT_NEAR(dv, -0.5 * adv, 1e-12);
  EXPECT_NEAR(dl[1], adv * (0.5 - 1), 1e-12);
  EXPECT_EQ(dt, 1.0);
}

TEST(NnA3cLoss, GradientsMatchFiniteDifferences) {
  const int T = 20, A = 5;
  Rng rng(41);
  std::vector<double> logits = uniform(size_t(A) * T, rng, -2, 2), values = uniform(T, rng),
                      rewards = uniform(T, rng), trp = uniform(T, rng), target = uniform(T, rng);
  std::vector<int> actions;
  for (int t = 0; t < T; ++t) actions.push_back(int(rng.uniform_int(uint64_t(A))));
  A3cLossConfig cfg;
  cfg.gamma = 0.95;
  cfg.tau = 0.9;
  cfg.entropy_weight = 0.2;
  const double R = 0.7;
  std::vector<double> dl(logits.size()), dv(T), dt(T), tmp_l(logits.size()), tmp_v(T), tmp_t(T);
  a3c_loss<double>(cfg, T, A, logits.data(), actions.data(), values.data(), rewards.data(), R,
                   trp.data(), target.data(), dl.data(), dv.data(), dt.data());
  auto terms = [&] {
    return a3c_loss<double>(cfg, T, A, logits.data(), actions.data(), values.data(), rewards.data(),
                            R, trp.data(), target.data(), tmp_l.data(), tmp_v.data(), tmp_t.data());
  };
  for (size_t i = 0; i < logits.size(); ++i) {
    EXPECT_LT(rel_err(dl[i], numeric5(logits, i, [&] { return terms().total; })), kTol);
  }
  // GAE treats the values as constants, so the values' gradient is the critic term's.
  for (int t = 0; t < T; ++t) {
    EXPECT_LT(
        rel_err(dv[t], numeric5(values, t, [&] { return cfg.value_weight * terms().value_loss; })),
        kTol);
    EXPECT_LT(rel_err(dt[t], numeric5(trp, t, [&] { return terms().total; })), kTol);
  }
}

// ---------------------------------------------------------------------------------------
// Specs

std::string spec_error(const std::string& yaml) {
  try {
    NetSpec spec = NetSpec::parse(yaml, "net.yaml");
    Network<float> net(spec, {{1, 13, 13}, 4});
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(NnSpec, ErrorsNameTheKeyAndPlace) {
  EXPECT_NE(spec_error("encoder: [relu]\nlstn: 128\n").find("net.yaml:2:1: "), std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\nlstn: 128\n").find("unknown key 'lstn'"),
            std::string::npos);
  const std::string strid = spec_error("encoder:\n  - {conv: 16, kernel: 3, strid: 2}\n");
  EXPECT_NE(strid.find("net.yaml:2:"), std::string::npos) << strid;
  EXPECT_NE(strid.find("unknown key 'strid' in conv layer"), std::string::npos) << strid;
  EXPECT_NE(
      spec_error("encoder:\n  - {conv: 16, kernel: -3}\n")
          .find("net.yaml:2:24: conv layer key 'kernel' must be an integer in [1, 1024], got -3"),
      std::string::npos)
      << spec_error("encoder:\n  - {conv: 16, kernel: -3}\n");
  // As strict as a scenario: duplicate keys, ranges, did-you-mean (core check_keys and
  // resolve_params).
  EXPECT_EQ(spec_error("encoder: [relu]\nlstm: 8\nlstm: 16\n"),
            "net.yaml:3:1: duplicate key 'lstm' in network spec");
  EXPECT_EQ(spec_error("encoder: [{fc: 8, fc: 9}]\n"),
            "net.yaml:1:19: duplicate key 'fc' in layer encoder[0]");
  EXPECT_NE(spec_error("encoder: [{fc: 1000000}]\n")
                .find("fc layer key 'fc' must be an integer in [1, 65536], got 1000000"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\nlsmt: 8\n").find("(did you mean 'lstm'?)"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\nlstm: many\n").find("'lstm' must be an integer"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\ntrp: maybe\n").find("'trp' must be true or false"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu, sigmoid]\n").find("unknown layer 'sigmoid'"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [{conv: 8}]\n").find("conv layer needs 'kernel'"),
            std::string::npos);
  EXPECT_NE(spec_error("lstm: 8\n").find("missing key 'encoder'"), std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\nbody: [{conv: 8, kernel: 3}]\n").find("'body' takes fc"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [{fc: 8}, {conv: 8, kernel: 3}]\n").find("conv after fc"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [{conv: 8, kernel: 20}]\n").find("does not fit its input 1x13x13"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu\n").find("net.yaml:2:1: invalid YAML"), std::string::npos)
      << spec_error("encoder: [relu\n");
  EXPECT_EQ(spec_error("encoder: [relu]\ntracker_aware: true\n").find("no error"),
            std::string::npos);  // needs the tracker's action count
  EXPECT_NE(spec_error("encoder: [relu]\ntracker_aware: true\n").find("tracker_aware"),
            std::string::npos);
  EXPECT_THROW(NetSpec::load_file("plugins/a3c/nn/specs/missing.yaml"), Error);
}

// Specs within every key's range can still ask for absurd layers (a 65536-channel conv with
// kernel and padding 1024 on a 13x13 view is 7e16 values): refused by the layer limit, the
// entry named, before an int overflows or anything is allocated (tests/fuzz/netspec_fuzz).
TEST(NnSpec, HugeLayersAreRefusedByALimit) {
  EXPECT_NE(spec_error("encoder: [{conv: 65536, kernel: 1024, padding: 1024}]\n")
                .find("net.yaml:1:11: network spec: its weights would be 68719476736 values, more "
                      "than the limit 67108864"),
            std::string::npos)
      << spec_error("encoder: [{conv: 65536, kernel: 1024, padding: 1024}]\n");
  EXPECT_NE(spec_error("encoder: [{conv: 1, kernel: 1024, padding: 1024}]\n")
                .find("its unrolled input would be"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [{fc: 65536}, {fc: 65536}]\n").find("its weights would be"),
            std::string::npos);
  EXPECT_NE(spec_error("encoder: [relu]\nlstm: 65536\n").find("the LSTM's weights would be"),
            std::string::npos);
  std::string many = "encoder: [{fc: 8000}";
  for (int i = 0; i < 8; ++i) many += ", {fc: 8000}";
  EXPECT_NE(spec_error(many + "]\n").find("the network would have"), std::string::npos)
      << spec_error(many + "]\n");
  // The shipped specs are far inside, at the 3D world's largest image too.
  for (const char* name : {"tracker_3d", "target_3d"})
    EXPECT_NO_THROW(
        Network<float>(NetSpec::load_file(std::string("plugins/a3c/nn/specs/") + name + ".yaml"),
                       {{3, 512, 512}, 7, 7}))
        << name;
}

TEST(NnSpec, MaxpoolDefaultsAndOptions) {
  const NetSpec s =
      NetSpec::parse("encoder: [maxpool, {maxpool: 3}, {maxpool: 3, stride: 1}]\n", "x");
  ASSERT_EQ(s.encoder.size(), 3u);
  EXPECT_EQ(s.encoder[0].kernel, 2);
  EXPECT_EQ(s.encoder[0].stride, 2);
  EXPECT_EQ(s.encoder[1].stride, 3);
  EXPECT_EQ(s.encoder[2].stride, 1);
  EXPECT_EQ(s.lstm, 0);
  EXPECT_FALSE(s.trp);
}

}  // namespace
}  // namespace advat::a3c::nn
