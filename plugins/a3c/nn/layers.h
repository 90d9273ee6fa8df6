// Hand-written layers for the small A3C networks (paper 4.3): conv2d, maxpool2d, relu and
// linear over Eigen, each with its backward pass. A layer owns no weights: it reads them from
// a flat parameter array at offsets recorded in a ParamLayout, so that a whole network's
// weights are one contiguous block (Hogwild sharing, one-memcpy sync, one-blob checkpoints).
//
// Activations are matrices with one column per image (batch); images are stored HWC
// (channels fastest) so that im2col copies contiguous runs and a conv's GEMM output is
// already the next layer's input. Layers are templates on the scalar: float for training,
// double for the finite-difference tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/StdVector>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "advat/rng.h"
#include "advat/types.h"

namespace advat::a3c::nn {

// Buffers that feed Eigen kernels are aligned to Eigen's vector width: with unaligned
// buffers Eigen peels a different number of leading elements, which changes the summation
// order and so the low bits of results from one run to the next (breaking "same seed, same
// result").
template <typename S>
using AlignedVec = std::vector<S, Eigen::aligned_allocator<S>>;

template <typename S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S>
using MatMap = Eigen::Map<Mat<S>>;
template <typename S>
using CMatMap = Eigen::Map<const Mat<S>>;
template <typename S>
using VecMap = Eigen::Map<Vec<S>>;
template <typename S>
using CVecMap = Eigen::Map<const Vec<S>>;
template <typename S>
using ArrMap = Eigen::Map<Eigen::Array<S, Eigen::Dynamic, 1>>;
template <typename S>
using CArrMap = Eigen::Map<const Eigen::Array<S, Eigen::Dynamic, 1>>;

// One matrix product C (m x n) = A (m x k) B (k x n) that a layer's pass amounts to, for
// nn_bench's per-layer table (2 m n k FLOPs, timed against a plain GEMM of the same shape).
struct GemmShape {
  long m = 0, n = 0, k = 0;
};

// One named slice of the flat parameter array.
struct ParamBlock {
  std::string name;   // "encoder.0.conv.weight", "lstm.bias", ...
  size_t offset = 0;  // in scalars from the start of the array
  size_t size = 0;
  int fan_in = 0, fan_out = 0;  // for Glorot init; both 0 for a bias
  bool is_bias() const { return fan_in == 0; }
};

// Where every layer's parameters live in the flat array. Blocks start on 64-byte
// boundaries (16 floats); the padding between blocks stays zero and gets zero gradient.
class ParamLayout {
 public:
  static constexpr size_t kAlign = 16;
  size_t add_weight(const std::string& name, size_t size, int fan_in, int fan_out);
  size_t add_bias(const std::string& name, size_t size);
  size_t size() const { return size_; }
  const std::vector<ParamBlock>& blocks() const { return blocks_; }
  // Glorot-uniform weights (limit sqrt(6 / (fan_in + fan_out))), zero biases and padding.
  // Draws the same numbers for float and double, so both instantiations agree.
  template <typename S>
  void init(S* params, Rng& rng) const;

 private:
  size_t add(ParamBlock b);
  std::vector<ParamBlock> blocks_;
  size_t size_ = 0;
};

// A feed-forward layer over a batch of n columns. x is in_size() x n, y is out_size() x n,
// cache is cache_size() x n (kept from forward for backward); scratch holds scratch_size()
// scalars, whatever n (backward works through the batch in pieces that fit).
template <typename S>
class Layer {
 public:
  virtual ~Layer() = default;
  virtual const char* kind() const = 0;
  int in_size() const { return in_size_; }
  int out_size() const { return out_size_; }
  // Output image shape (for conv/pool) or {out_size, 1, 1} for flat layers.
  Shape out_shape() const { return out_shape_; }
  virtual int cache_size() const { return 0; }
  virtual int scratch_size() const { return 0; }
  // False if forward only fills the cache for backward and accepts a null cache then.
  virtual bool forward_uses_cache() const { return cache_size() > 0; }
  // False if backward never reads the cache (it recomputes what it needs from x): then the
  // cache is forward's workspace, and a rollout keeps one step of it instead of every step.
  virtual bool backward_uses_cache() const { return cache_size() > 0; }
  // Records this layer's parameter blocks (prefix names them) and their offsets.
  virtual void declare(ParamLayout& layout, const std::string& prefix) {}
  // The products of forward (backward = false) or backward over n columns; none for
  // layers without weights. with_dx: backward also computes dL/dx.
  virtual std::vector<GemmShape> gemms(int n, bool backward, bool with_dx) const { return {}; }

  virtual void forward(const S* params, const S* x, S* y, S* cache, int n) const = 0;
  // Adds dL/dparams into grads; writes (overwrites) dL/dx into dx unless dx is null.
  // dx and dy never alias.
  virtual void backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                        S* grads, S* scratch, int n) const = 0;

 protected:
  int in_size_ = 0, out_size_ = 0;
  Shape out_shape_;
};

// 2-D convolution with square kernel, stride and zero padding.
// Forward: direct loops over a zero-padded copy of the image, with sums of kConvLanes
// output channels held in registers, when out_ch is a multiple of kConvLanes (every conv
// of the shipped nets); else im2col + GEMM. The im2col matrix is k*k times the image, and
// Eigen packs it once more before multiplying: the direct loops copy neither.
// Backward: patches of kMinGemmPatch or more scalars take GEMMs, or walk only the nonzero
// output gradients when they are sparse (behind maxpool + ReLU). Shorter patches (a first
// layer's 5x5x1) would make GEMMs with a tiny inner dimension, which Eigen runs far below
// its peak: they take direct loops too.
// The cache is forward's workspace only (the padded image or the im2col matrix): backward
// gathers what it needs again from x, so a rollout does not keep every step's patches.
// Weight: out_ch x (k*k*in_ch) column-major, patch index (ky, kx, ci); bias: out_ch.
inline constexpr int kConvLanes = 16;

template <typename S>
class Conv2d : public Layer<S> {
 public:
  // Patches shorter than this take the direct backward.
  static constexpr int kMinGemmPatch = 64;
  Conv2d(Shape in, int out_channels, int kernel, int stride, int padding);
  const char* kind() const override { return "conv"; }
  bool direct_forward() const { return out_ch_ % kConvLanes == 0 || direct_backward(); }
  bool direct_backward() const { return patch_ < kMinGemmPatch; }
  // Images per GEMM of the dense backward: about kDenseColumns columns, at least one image.
  static constexpr int kDenseColumns = 2048;
  int dense_chunk() const { return std::max(1, kDenseColumns / positions_); }
  int cache_size() const override { return direct_forward() ? padded_size() : patch_ * positions_; }
  int scratch_size() const override;
  bool backward_uses_cache() const override { return false; }
  void declare(ParamLayout& layout, const std::string& prefix) override;
  std::vector<GemmShape> gemms(int n, bool backward, bool with_dx) const override;
  void forward(const S* params, const S* x, S* y, S* cache, int n) const override;
  void backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                S* grads, S* scratch, int n) const override;

 private:
  // The patch of output position (oy, ox), patch_ scalars, into dst.
  void patch_at(const S* x, int oy, int ox, S* dst) const;
  void im2col(const S* x, S* col) const;
  void col2im(const S* col, S* dx) const;
  // Adds one output position's patch gradient into dx (one column of col2im).
  void add_patch(const S* patch, int oy, int ox, S* dx) const;
  bool use_sparse_backward(const S* dy, int n) const;
  size_t sparse_scratch_size() const;
  void sparse_backward(const S* params, const S* x, const S* dy, S* dx, S* grads, S* scratch,
                       int n) const;
  // The direct loops.
  int padded_w() const { return in_.w + 2 * pad_; }
  int padded_size() const { return in_.c * (in_.h + 2 * pad_) * padded_w(); }
  // x zero-padded by pad_ on every side into dst (padded_size() scalars).
  void pad_image(const S* x, S* dst) const;
  void forward_direct(const S* params, const S* x, S* y, S* xpad, int n) const;
  void backward_direct(const S* params, const S* x, const S* dy, S* dx, S* grads, S* scratch,
                       int n) const;
  Shape in_;
  int out_ch_, k_, stride_, pad_, patch_, positions_;
  size_t w_ = 0, b_ = 0;
};

// Max pooling (no padding, floor output size as in PyTorch). Ties go to the first maximum
// in the window, in forward and in backward alike. The cache holds, per output, the index
// in its window (ky * kernel + kx) of the maximum, so backward needs neither x nor y.
template <typename S>
class MaxPool2d : public Layer<S> {
 public:
  MaxPool2d(Shape in, int kernel, int stride);
  const char* kind() const override { return "maxpool"; }
  int cache_size() const override { return this->out_size_; }
  bool forward_uses_cache() const override { return false; }
  void forward(const S* params, const S* x, S* y, S* cache, int n) const override;
  void backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                S* grads, S* scratch, int n) const override;

 private:
  static constexpr int kChunk = 64;  // channels per pass of forward's window walk
  Shape in_;
  int k_, stride_;
};

template <typename S>
class Relu : public Layer<S> {
 public:
  explicit Relu(Shape in);
  const char* kind() const override { return "relu"; }
  void forward(const S* params, const S* x, S* y, S* cache, int n) const override;
  void backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                S* grads, S* scratch, int n) const override;
};

// Fully connected: y = W x + b, W out x in column-major.
template <typename S>
class Linear : public Layer<S> {
 public:
  Linear(int in, int out);
  const char* kind() const override { return "fc"; }
  void declare(ParamLayout& layout, const std::string& prefix) override;
  std::vector<GemmShape> gemms(int n, bool backward, bool with_dx) const override;
  void forward(const S* params, const S* x, S* y, S* cache, int n) const override;
  void backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                S* grads, S* scratch, int n) const override;

 private:
  size_t w_ = 0, b_ = 0;
};

// LSTM cell with PyTorch's gate order (i, f, g, o), one bias (PyTorch's b_ih + b_hh).
// The weight is [W_ih | W_hh], 4H x (I + H) column-major, applied to [x; h_prev] so one
// GEMV (one GEMM over n episodes) computes all gates. The cell has no layer interface: the
// network drives it step by step forward and runs BPTT over a rollout with backward().
template <typename S>
class LstmCell {
 public:
  LstmCell(int input, int hidden) : in_(input), hidden_(hidden) {}
  int input_size() const { return in_; }
  int hidden() const { return hidden_; }
  void declare(ParamLayout& layout, const std::string& prefix);
  // The products of one forward step, or of backward over T steps (see Layer::gemms), for
  // n episodes side by side.
  std::vector<GemmShape> gemms(int T, bool backward, bool with_dx, int n = 1) const;
  // One step of n episodes, one column each: xh: [x; h_prev] (I + H) x n; c_prev: H x n.
  // Writes gates (4H x n, after the nonlinearities), c, tanh(c) and h (H x n each).
  void forward(const S* params, const S* xh, const S* c_prev, S* gates, S* c, S* tanh_c, S* h,
               int n = 1) const;
  // BPTT over T steps of n episodes. Inputs hold n columns per step (column t * n + j is
  // episode j at step t): xh (I+H), c_prev H, gates 4H, tanh_c H, dh (dL/dh from the layers
  // above) H. The state before step 0 is a constant (truncated BPTT), and so is the state
  // entering step t of episode j where starts[t * n + j] is set (it was reset there: no
  // gradient flows to the episode before). dz is 4H x (T n) + 2H n scratch (it ends holding
  // the gate gradients); writes dL/dx (I x T n) into dx unless null; accumulates parameter
  // gradients.
  void backward(const S* params, int T, const S* xh, const S* c_prev, const S* gates,
                const S* tanh_c, const S* dh, S* dz, S* dx, S* grads, int n = 1,
                const uint8_t* starts = nullptr) const;

 private:
  int in_, hidden_;
  size_t w_ = 0, b_ = 0;
};

// Policy-head helpers over logits of n <= kMaxActions actions.
inline constexpr int kMaxActions = 64;
template <typename S>
void log_softmax(const S* logits, int n, S* out);
// Entropy of softmax(logits) and, if grad is non-null, dEntropy/dlogits.
template <typename S>
S softmax_entropy(const S* logits, int n, S* grad);
// Samples from softmax(logits) with one uniform draw.
template <typename S>
int sample_action(const S* logits, int n, Rng& rng);
template <typename S>
int argmax_action(const S* logits, int n);

}  // namespace advat::a3c::nn
