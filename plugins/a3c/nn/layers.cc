#include "a3c/nn/layers.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace advat::a3c::nn {

// ---------------------------------------------------------------------------------------
// ParamLayout

size_t ParamLayout::add(ParamBlock b) {
  b.offset = (size_ + kAlign - 1) / kAlign * kAlign;
  size_ = b.offset + b.size;
  blocks_.push_back(b);
  return b.offset;
}

size_t ParamLayout::add_weight(const std::string& name, size_t size, int fan_in, int fan_out) {
  return add({name, 0, size, fan_in, fan_out});
}

size_t ParamLayout::add_bias(const std::string& name, size_t size) {
  return add({name, 0, size, 0, 0});
}

template <typename S>
void ParamLayout::init(S* params, Rng& rng) const {
  std::fill(params, params + size_, S(0));
  for (const ParamBlock& b : blocks_) {
    if (b.is_bias()) continue;
    const double limit = std::sqrt(6.0 / (b.fan_in + b.fan_out));
    for (size_t i = 0; i < b.size; ++i) params[b.offset + i] = S(rng.uniform(-limit, limit));
  }
}

// ---------------------------------------------------------------------------------------
// Conv2d

template <typename S>
Conv2d<S>::Conv2d(Shape in, int out_channels, int kernel, int stride, int padding)
    : in_(in), out_ch_(out_channels), k_(kernel), stride_(stride), pad_(padding) {
  const int ho = (in.h + 2 * padding - kernel) / stride + 1;
  const int wo = (in.w + 2 * padding - kernel) / stride + 1;
  patch_ = kernel * kernel * in.c;
  positions_ = ho * wo;
  this->in_size_ = in.size();
  this->out_shape_ = {out_channels, ho, wo};
  this->out_size_ = this->out_shape_.size();
}

template <typename S>
void Conv2d<S>::declare(ParamLayout& layout, const std::string& prefix) {
  w_ = layout.add_weight(prefix + ".weight", size_t(out_ch_) * patch_, patch_, out_ch_ * k_ * k_);
  b_ = layout.add_bias(prefix + ".bias", out_ch_);
}

template <typename S>
std::vector<GemmShape> Conv2d<S>::gemms(int n, bool backward, bool with_dx) const {
  const long cols = long(positions_) * n;
  if (!backward) return {{out_ch_, cols, patch_}};
  std::vector<GemmShape> g{{out_ch_, patch_, cols}};  // dW = dY col^T
  if (with_dx) g.push_back({patch_, cols, out_ch_});  // d_col = W^T dY
  return g;
}

template <typename S>
void Conv2d<S>::patch_at(const S* x, int oy, int ox, S* dst) const {
  const int c = in_.c, run = k_ * c;  // one kernel row of a patch is contiguous in HWC
  const int ix0 = ox * stride_ - pad_;
  const bool cols_in = ix0 >= 0 && ix0 + k_ <= in_.w;
  for (int ky = 0; ky < k_; ++ky, dst += run) {
    const int iy = oy * stride_ - pad_ + ky;
    if (iy < 0 || iy >= in_.h) {
      std::fill(dst, dst + run, S(0));
    } else if (cols_in) {
      const S* src = x + (size_t(iy) * in_.w + ix0) * c;
      for (int i = 0; i < run; ++i) dst[i] = src[i];
    } else {
      for (int kx = 0; kx < k_; ++kx) {
        const int ix = ix0 + kx;
        const bool in = ix >= 0 && ix < in_.w;
        const S* src = x + (size_t(iy) * in_.w + ix) * c;
        for (int ci = 0; ci < c; ++ci) dst[kx * c + ci] = in ? src[ci] : S(0);
      }
    }
  }
}

template <typename S>
void Conv2d<S>::im2col(const S* x, S* col) const {
  const int wo = this->out_shape_.w;
  for (int p = 0; p < positions_; ++p) patch_at(x, p / wo, p % wo, col + size_t(p) * patch_);
}

template <typename S>
void Conv2d<S>::add_patch(const S* patch, int oy, int ox, S* dx) const {
  const int c = in_.c, run = k_ * c;
  const int ix0 = ox * stride_ - pad_;
  const bool cols_in = ix0 >= 0 && ix0 + k_ <= in_.w;
  for (int ky = 0; ky < k_; ++ky, patch += run) {
    const int iy = oy * stride_ - pad_ + ky;
    if (iy < 0 || iy >= in_.h) continue;
    if (cols_in) {
      S* d = dx + (size_t(iy) * in_.w + ix0) * c;
      for (int i = 0; i < run; ++i) d[i] += patch[i];
      continue;
    }
    for (int kx = 0; kx < k_; ++kx) {
      const int ix = ix0 + kx;
      if (ix < 0 || ix >= in_.w) continue;
      S* d = dx + (size_t(iy) * in_.w + ix) * c;
      for (int ci = 0; ci < c; ++ci) d[ci] += patch[kx * c + ci];
    }
  }
}

template <typename S>
void Conv2d<S>::col2im(const S* col, S* dx) const {
  std::fill(dx, dx + in_.size(), S(0));
  const int wo = this->out_shape_.w;
  for (int p = 0; p < positions_; ++p) add_patch(col + size_t(p) * patch_, p / wo, p % wo, dx);
}

template <typename S>
int Conv2d<S>::scratch_size() const {
  // Direct: the padded image, its gradient and a dW accumulator. Else the patches of one
  // chunk of images (the dense backward goes chunk by chunk), or the sparse one's buffers
  // if more.
  if (direct_backward()) return 2 * padded_size() + patch_ * out_ch_;
  return int(std::max(size_t(patch_) * positions_ * dense_chunk(), sparse_scratch_size()));
}

template <typename S>
void Conv2d<S>::forward(const S* params, const S* x, S* y, S* cache, int n) const {
  if (direct_forward()) {
    forward_direct(params, x, y, cache, n);
    return;
  }
  const size_t col_size = size_t(patch_) * positions_;
  for (int j = 0; j < n; ++j) im2col(x + size_t(j) * in_.size(), cache + j * col_size);
  CMatMap<S> w(params + w_, out_ch_, patch_);
  CVecMap<S> b(params + b_, out_ch_);
  CMatMap<S> col(cache, patch_, size_t(positions_) * n);
  MatMap<S> out(y, out_ch_, size_t(positions_) * n);
  out.noalias() = w * col;
  out.colwise() += b;
}

template <typename S>
void Conv2d<S>::backward(const S* params, const S* x, const S* y, const S* cache, const S* dy,
                         S* dx, S* grads, S* scratch, int n) const {
  if (direct_backward()) {
    backward_direct(params, x, dy, dx, grads, scratch, n);
    return;
  }
  const size_t cols = size_t(positions_) * n;
  CMatMap<S> d_out(dy, out_ch_, cols);
  if (use_sparse_backward(dy, n)) {
    sparse_backward(params, x, dy, dx, grads, scratch, n);
    return;
  }
  // Chunk by chunk of images, so that scratch holds a chunk's patches, not a rollout's
  // (185 MB for the 3D target's second conv); the chunks are long enough for GEMMs that run
  // near their peak. The patches again (the cache is not read: backward_uses_cache()), then
  // d_col over them once dW is done.
  VecMap<S>(grads + b_, out_ch_) += d_out.rowwise().sum();
  MatMap<S> dw(grads + w_, out_ch_, patch_);
  CMatMap<S> w(params + w_, out_ch_, patch_);
  const size_t col_size = size_t(patch_) * positions_;
  for (int j0 = 0; j0 < n; j0 += dense_chunk()) {
    const int m = std::min(dense_chunk(), n - j0);
    MatMap<S> col(scratch, patch_, size_t(positions_) * m);
    CMatMap<S> d_out_chunk(dy + size_t(j0) * positions_ * out_ch_, out_ch_, col.cols());
    for (int j = 0; j < m; ++j) im2col(x + size_t(j0 + j) * in_.size(), scratch + j * col_size);
    dw.noalias() += d_out_chunk * col.transpose();
    if (dx == nullptr) continue;
    col.noalias() = w.transpose() * d_out_chunk;
    for (int j = 0; j < m; ++j) col2im(scratch + j * col_size, dx + size_t(j0 + j) * in_.size());
  }
}

// Sums of kLanes scalars held in registers by the kernels below: fixed-size Eigen arrays,
// one AVX-512 or two AVX2 vectors of floats.
namespace {

constexpr int kLanes = kConvLanes;
template <typename S>
using Lanes = Eigen::Array<S, kLanes, 1>;
template <typename S>
using LanesMap = Eigen::Map<Lanes<S>>;
template <typename S>
using CLanesMap = Eigen::Map<const Lanes<S>>;

// f(std::integral_constant<int, count>{}) for a count in [1, Max] known only at run time:
// the kernels take their block sizes as template arguments, so that sums stay in registers.
template <int Max, typename F>
void with_block(int count, F&& f) {
  if constexpr (Max > 1)
    if (count < Max) return with_block<Max - 1>(count, f);
  f(std::integral_constant<int, Max>{});
}

}  // namespace

// Behind max pooling and a ReLU, at most a quarter (typically an eighth) of the conv
// outputs get a gradient. Then the two products of backward are cheaper as passes over the
// nonzeros alone: dW row c gets the patches of channel c's nonzeros, each scaled by its g,
// and each position's patch gradient is its nonzeros' weight rows, scaled likewise.
// Each pass works on one kernel row at a time (k * in_ch scalars, contiguous in the padded
// HWC image and in a row-major W) and sums up to 6 x kLanes of it in registers over a whole
// list of nonzeros. A pass over whole 800-scalar patch rows instead streams W and dW (100 KB
// each for 32 x 5x5x32) from L2 at every nonzero, and ran at a fifth of this speed.
// (Short patches never get here: they take the direct backward.)
template <typename S>
bool Conv2d<S>::use_sparse_backward(const S* dy, int n) const {
  const size_t total = size_t(out_ch_) * positions_ * n;
  size_t nonzero = 0;
  for (size_t i = 0; i < total; ++i) nonzero += dy[i] != S(0);
  return 4 * nonzero <= total;
}

template <typename S>
size_t Conv2d<S>::sparse_scratch_size() const {
  return 2 * size_t(out_ch_) * patch_ + 2 * size_t(padded_size());
}

namespace {

// One image's nonzero output gradients, listed by position and, sorted stably by channel,
// by channel.
template <typename S>
struct Nonzeros {
  // Position p's channels and values: entries [at_position[p], at_position[p + 1]).
  std::vector<int> at_position, channel;
  std::vector<S> position_g;
  // Channel c's values and their positions' origin_of[p], positions ascending: entries
  // [at_channel[c], at_channel[c + 1]).
  std::vector<int> at_channel, origin;
  std::vector<S> channel_g;

  // g: positions x channels, channels fastest.
  void gather(const S* __restrict g, int positions, int channels, const int* origin_of) {
    at_position.resize(positions + 1);
    const size_t room = size_t(positions) * channels;
    if (channel.size() < room) channel.resize(room), position_g.resize(room);
    int* __restrict ch = channel.data();
    S* __restrict pg = position_g.data();
    int n = 0;
    for (int p = 0; p < positions; ++p, g += channels) {
      at_position[p] = n;
      for (int c = 0; c < channels; ++c) {  // branch-free: write the slot, keep it if nonzero
        ch[n] = c;
        pg[n] = g[c];
        n += g[c] != S(0);
      }
    }
    at_position[positions] = n;
    at_channel.assign(channels + 1, 0);
    for (int e = 0; e < n; ++e) ++at_channel[ch[e] + 1];
    for (int c = 0; c < channels; ++c) at_channel[c + 1] += at_channel[c];
    origin.resize(n);
    channel_g.resize(n);
    cursor.assign(at_channel.begin(), at_channel.end() - 1);
    for (int p = 0; p < positions; ++p)
      for (int e = at_position[p]; e < at_position[p + 1]; ++e) {
        const int slot = cursor[ch[e]]++;
        origin[slot] = origin_of[p];
        channel_g[slot] = pg[e];
      }
  }

 private:
  std::vector<int> cursor;
};

// dst[0, R * kLanes) += sum over entries e of g[e] * (base + index[e] * scale)[0, R * kLanes),
// the sum held in registers.
template <typename S, int R>
void add_scaled_sum_lanes(const S* base, const int* index, size_t scale, const S* g, int count,
                          S* dst) {
  Lanes<S> acc[R];
  for (int i = 0; i < R; ++i) acc[i].setZero();
  for (int e = 0; e < count; ++e) {
    const S* src = base + index[e] * scale;
    for (int i = 0; i < R; ++i) acc[i] += g[e] * CLanesMap<S>(src + i * kLanes);
  }
  for (int i = 0; i < R; ++i) LanesMap<S>(dst + i * kLanes) += acc[i];
}

// The same over len scalars: 6 x kLanes at a time (their sums and one operand fit AVX2's 16
// vector registers), then a scalar tail.
template <typename S>
void add_scaled_sum(const S* base, const int* index, size_t scale, const S* g, int count, int len,
                    S* dst) {
  if (count == 0) return;
  int r = 0;
  for (; r + kLanes <= len; r += 6 * kLanes) {
    const S* b = base + r;
    with_block<6>((len - r) / kLanes, [&](auto blocks) {
      add_scaled_sum_lanes<S, blocks()>(b, index, scale, g, count, dst + r);
    });
  }
  for (r = len / kLanes * kLanes; r < len; ++r) {
    S s = 0;
    for (int e = 0; e < count; ++e) s += g[e] * base[index[e] * scale + r];
    dst[r] += s;
  }
}

}  // namespace

template <typename S>
void Conv2d<S>::sparse_backward(const S* params, const S* x, const S* dy, S* dx, S* grads,
                                S* scratch, int n) const {
  using RowMat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // Scratch: W and dW with one contiguous row of patch_ scalars per output channel, the
  // padded image and its gradient.
  S* w_rows = scratch;
  S* dw_rows = w_rows + size_t(out_ch_) * patch_;
  S* xpad = dw_rows + size_t(out_ch_) * patch_;
  S* dxpad = xpad + padded_size();
  Eigen::Map<RowMat>(w_rows, out_ch_, patch_) = CMatMap<S>(params + w_, out_ch_, patch_);
  std::fill(dw_rows, dw_rows + size_t(out_ch_) * patch_, S(0));
  S* db = grads + b_;
  const int wo = this->out_shape_.w, oc = out_ch_, run = k_ * in_.c;
  const int line = padded_w() * in_.c;  // scalars per padded image row
  // The top-left of each position's patch in the padded image.
  thread_local std::vector<int> origin;
  origin.resize(positions_);
  for (int p = 0; p < positions_; ++p)
    origin[p] = int(size_t(p / wo) * stride_ * line + size_t(p % wo) * stride_ * in_.c);
  thread_local Nonzeros<S> nz;
  for (int j = 0; j < n; ++j) {
    const S* gj = dy + size_t(j) * positions_ * oc;
    for (int p = 0; p < positions_; ++p)  // each bias sums in position order
      for (int c = 0; c < oc; ++c) db[c] += gj[size_t(p) * oc + c];
    nz.gather(gj, positions_, oc, origin.data());
    const S* img = x + size_t(j) * in_.size();
    if (pad_ > 0) {
      pad_image(img, xpad);
      img = xpad;
    }
    for (int c = 0; c < oc; ++c) {
      const int b = nz.at_channel[c], count = nz.at_channel[c + 1] - b;
      for (int ky = 0; ky < k_; ++ky)
        add_scaled_sum(img + ky * line, &nz.origin[b], 1, &nz.channel_g[b], count, run,
                       dw_rows + size_t(c) * patch_ + ky * run);
    }
    if (!dx) continue;
    std::fill(dxpad, dxpad + padded_size(), S(0));
    // Kernel row outermost, so that its slice of W stays in L1 over all positions.
    for (int ky = 0; ky < k_; ++ky)
      for (int p = 0; p < positions_; ++p) {
        const int b = nz.at_position[p], count = nz.at_position[p + 1] - b;
        add_scaled_sum(w_rows + ky * run, &nz.channel[b], patch_, &nz.position_g[b], count, run,
                       dxpad + origin[p] + ky * line);
      }
    S* dxj = dx + size_t(j) * in_.size();
    const size_t width = size_t(in_.w) * in_.c;
    for (int iy = 0; iy < in_.h; ++iy) {
      const S* src = dxpad + (size_t(iy + pad_) * padded_w() + pad_) * in_.c;
      std::copy(src, src + width, dxj + iy * width);
    }
  }
  MatMap<S>(grads + w_, out_ch_, patch_) += Eigen::Map<const RowMat>(dw_rows, out_ch_, patch_);
}

// The direct loops. With the image zero-padded, output position (oy, ox) reads k rows of
// run = k * in_ch contiguous scalars, each scaling one contiguous weight column of out_ch
// scalars (the weight is column-major), and nothing of size k*k*image is written. When
// out_ch is a multiple of kLanes, the kernels below keep their sums in registers: blocks of
// kLanes output channels as fixed-size Eigen arrays (one AVX-512 or two AVX2 vectors of
// floats), several positions (forward) or patch entries (dW) at a time so that the
// multiply-adds are independent. Other widths take plain loops (only short patches do:
// longer ones with such widths take im2col + GEMM).
namespace {

template <typename S>
struct ConvRow {
  const S* img;    // the padded image, at the top-left of output row oy's patches
  size_t line;     // scalars per padded image row
  int step;        // scalars between two horizontally adjacent patches (stride * in_ch)
  int k, run, oc;  // kernel size, k * in_ch, output channels
};

// Outputs of P adjacent positions starting at ox, channels [cb, cb + B * kLanes).
template <typename S, int P, int B>
void forward_lanes(const ConvRow<S>& cr, const S* w, const S* b, int ox, int cb, S* y) {
  Lanes<S> acc[B][P];
  for (int c = 0; c < B; ++c)
    for (int p = 0; p < P; ++p) acc[c][p] = CLanesMap<S>(b + cb + c * kLanes);
  for (int ky = 0; ky < cr.k; ++ky) {
    const S* row = cr.img + ky * cr.line + size_t(ox) * cr.step;
    const S* wk = w + size_t(ky) * cr.run * cr.oc + cb;
    for (int r = 0; r < cr.run; ++r) {
      Lanes<S> wv[B];
      for (int c = 0; c < B; ++c) wv[c] = CLanesMap<S>(wk + size_t(r) * cr.oc + c * kLanes);
      for (int p = 0; p < P; ++p) {
        const S v = row[p * cr.step + r];
        for (int c = 0; c < B; ++c) acc[c][p] += v * wv[c];
      }
    }
  }
  for (int c = 0; c < B; ++c)
    for (int p = 0; p < P; ++p)
      LanesMap<S>(y + size_t(ox + p) * cr.oc + cb + c * kLanes) = acc[c][p];
}

// One output row, channels [cb, cb + B * kLanes): 6 positions at a time, then the rest.
template <typename S, int B>
void forward_row_lanes(const ConvRow<S>& cr, const S* w, const S* b, int wo, int cb, S* y) {
  int ox = 0;
  for (; ox + 6 <= wo; ox += 6) forward_lanes<S, 6, B>(cr, w, b, ox, cb, y);
  if (ox < wo)
    with_block<5>(wo - ox,
                  [&](auto positions) { forward_lanes<S, positions(), B>(cr, w, b, ox, cb, y); });
}

// Channel blocks per pass of forward: with AVX-512's 32 vector registers, two blocks of 6
// positions (12 sums) share each broadcast input, so that loads no longer outnumber the
// multiply-adds. AVX2's 16 registers hold one block.
#ifdef __AVX512F__
constexpr int kForwardBlocks = 2;
#else
constexpr int kForwardBlocks = 1;
#endif

// dW for patch entries [r0, r0 + R) of kernel row ky and channels [cb, cb + kLanes), summed
// over the row's wo positions. g is the row's output gradient (wo x oc).
template <typename S, int R>
void weight_grad_lanes(const ConvRow<S>& cr, const S* g, int wo, int ky, int r0, int cb, S* dw) {
  S* dwk = dw + (size_t(ky) * cr.run + r0) * cr.oc + cb;
  Lanes<S> acc[R];
  for (int i = 0; i < R; ++i) acc[i] = LanesMap<S>(dwk + size_t(i) * cr.oc);
  const S* row = cr.img + ky * cr.line + r0;
  for (int ox = 0; ox < wo; ++ox) {
    const Lanes<S> gv = CLanesMap<S>(g + size_t(ox) * cr.oc + cb);
    const S* v = row + size_t(ox) * cr.step;
    for (int i = 0; i < R; ++i) acc[i] += v[i] * gv;
  }
  for (int i = 0; i < R; ++i) LanesMap<S>(dwk + size_t(i) * cr.oc) = acc[i];
}

}  // namespace

template <typename S>
void Conv2d<S>::pad_image(const S* x, S* dst) const {
  const int c = in_.c, wp = padded_w(), run = in_.w * c;
  std::fill(dst, dst + padded_size(), S(0));
  for (int iy = 0; iy < in_.h; ++iy)
    std::copy(x + size_t(iy) * run, x + size_t(iy + 1) * run,
              dst + (size_t(iy + pad_) * wp + pad_) * c);
}

template <typename S>
void Conv2d<S>::forward_direct(const S* params, const S* x, S* y, S* xpad, int n) const {
  const int ho = this->out_shape_.h, wo = this->out_shape_.w, oc = out_ch_;
  const S* w = params + w_;
  const S* b = params + b_;
  for (int j = 0; j < n; ++j) {
    const S* img = x + size_t(j) * in_.size();
    if (pad_ > 0) {
      pad_image(img, xpad);
      img = xpad;
    }
    ConvRow<S> cr{img, size_t(padded_w()) * in_.c, stride_ * in_.c, k_, k_ * in_.c, oc};
    S* yj = y + size_t(j) * this->out_size_;
    for (int oy = 0; oy < ho; ++oy) {
      cr.img = img + size_t(oy) * stride_ * cr.line;
      S* yrow = yj + size_t(oy) * wo * oc;
      if (oc % (kForwardBlocks * kLanes) == 0) {
        for (int cb = 0; cb < oc; cb += kForwardBlocks * kLanes)
          forward_row_lanes<S, kForwardBlocks>(cr, w, b, wo, cb, yrow);
        continue;
      }
      if (oc % kLanes == 0) {
        for (int cb = 0; cb < oc; cb += kLanes) forward_row_lanes<S, 1>(cr, w, b, wo, cb, yrow);
        continue;
      }
      for (int ox = 0; ox < wo; ++ox) {
        S* out = yrow + size_t(ox) * oc;
        for (int o = 0; o < oc; ++o) out[o] = b[o];
        for (int ky = 0; ky < k_; ++ky) {
          const S* row = cr.img + ky * cr.line + size_t(ox) * cr.step;
          for (int r = 0; r < cr.run; ++r) {
            const S* wcol = w + (size_t(ky) * cr.run + r) * oc;
            for (int o = 0; o < oc; ++o) out[o] += row[r] * wcol[o];
          }
        }
      }
    }
  }
}

template <typename S>
void Conv2d<S>::backward_direct(const S* params, const S* x, const S* dy, S* dx, S* grads,
                                S* scratch, int n) const {
  const int ho = this->out_shape_.h, wo = this->out_shape_.w, oc = out_ch_;
  const S* w = params + w_;
  S* xpad = scratch;
  S* dxpad = xpad + padded_size();
  S* dw = dxpad + padded_size();  // the same layout as the weight
  std::fill(dw, dw + size_t(patch_) * oc, S(0));
  S* db = grads + b_;
  for (int j = 0; j < n; ++j) {
    const S* img = x + size_t(j) * in_.size();
    if (pad_ > 0) {
      pad_image(img, xpad);
      img = xpad;
    }
    if (dx) std::fill(dxpad, dxpad + padded_size(), S(0));
    ConvRow<S> cr{img, size_t(padded_w()) * in_.c, stride_ * in_.c, k_, k_ * in_.c, oc};
    for (int oy = 0; oy < ho; ++oy) {
      cr.img = img + size_t(oy) * stride_ * cr.line;
      const S* g = dy + (size_t(j) * positions_ + size_t(oy) * wo) * oc;  // this row's
      // A plain loop: each bias sums in position order whatever grads' alignment.
      for (int ox = 0; ox < wo; ++ox)
        for (int o = 0; o < oc; ++o) db[o] += g[size_t(ox) * oc + o];
      if (oc % kLanes == 0) {
        for (int cb = 0; cb < oc; cb += kLanes)
          for (int ky = 0; ky < k_; ++ky)
            for (int r0 = 0; r0 < cr.run; r0 += 6)
              // up to 6 entries: 6 sums and the gradient fit AVX2's 16 registers
              with_block<6>(cr.run - r0, [&](auto entries) {
                weight_grad_lanes<S, entries()>(cr, g, wo, ky, r0, cb, dw);
              });
      } else {
        for (int ox = 0; ox < wo; ++ox)
          for (int ky = 0; ky < k_; ++ky)
            for (int r = 0; r < cr.run; ++r) {
              const S v = cr.img[ky * cr.line + size_t(ox) * cr.step + r];
              S* dwcol = dw + (size_t(ky) * cr.run + r) * oc;
              for (int o = 0; o < oc; ++o) dwcol[o] += v * g[size_t(ox) * oc + o];
            }
      }
      if (!dx) continue;
      // dL/dx: each patch entry gets the dot product of its weight column with g.
      S* dxrow = dxpad + (cr.img - img);
      for (int ox = 0; ox < wo; ++ox)
        for (int ky = 0; ky < k_; ++ky)
          for (int r = 0; r < cr.run; ++r) {
            const S* wcol = w + (size_t(ky) * cr.run + r) * oc;
            S s = 0;
            for (int o = 0; o < oc; ++o) s += wcol[o] * g[size_t(ox) * oc + o];
            dxrow[ky * cr.line + size_t(ox) * cr.step + r] += s;
          }
    }
    if (!dx) continue;
    S* dxj = dx + size_t(j) * in_.size();
    const size_t line = size_t(in_.w) * in_.c;
    for (int iy = 0; iy < in_.h; ++iy) {
      const S* src = dxpad + (size_t(iy + pad_) * padded_w() + pad_) * in_.c;
      std::copy(src, src + line, dxj + iy * line);
    }
  }
  VecMap<S>(grads + w_, size_t(patch_) * oc) += CVecMap<S>(dw, size_t(patch_) * oc);
}

// ---------------------------------------------------------------------------------------
// MaxPool2d

template <typename S>
MaxPool2d<S>::MaxPool2d(Shape in, int kernel, int stride) : in_(in), k_(kernel), stride_(stride) {
  this->in_size_ = in.size();
  this->out_shape_ = {in.c, (in.h - kernel) / stride + 1, (in.w - kernel) / stride + 1};
  this->out_size_ = this->out_shape_.size();
}

namespace {

// One window element v (len channels) against the running maximum: branch-free, so that
// it vectorises.
template <typename S>
void keep_max(const S* __restrict v, S e, int len, S* __restrict best, S* __restrict arg) {
  if (arg == nullptr) {  // evaluation: no backward, so no index to keep
    for (int i = 0; i < len; ++i) best[i] = v[i] > best[i] ? v[i] : best[i];
    return;
  }
  for (int i = 0; i < len; ++i) {
    const bool more = v[i] > best[i];
    best[i] = more ? v[i] : best[i];
    arg[i] = more ? e : arg[i];
  }
}

// d = (or += unless overwrite) g where the maximum was window element e, else 0.
template <typename S>
void route_gradient(const S* __restrict arg, const S* __restrict g, S e, int len, bool overwrite,
                    S* __restrict d) {
  if (overwrite) {
    for (int i = 0; i < len; ++i) d[i] = arg[i] == e ? g[i] : S(0);
  } else {
    for (int i = 0; i < len; ++i) d[i] += arg[i] == e ? g[i] : S(0);
  }
}

}  // namespace

// Channels are contiguous in HWC, so each window is walked with the channel loop innermost,
// kChunk channels at a time: branch-free and vectorised. (A search per channel
// mispredicted on every window.)
template <typename S>
void MaxPool2d<S>::forward(const S* params, const S* x, S* y, S* cache, int n) const {
  const int c = in_.c, ho = this->out_shape_.h, wo = this->out_shape_.w;
  for (int j = 0; j < n; ++j) {
    const S* xj = x + size_t(j) * this->in_size_;
    S* yj = y + size_t(j) * this->out_size_;
    S* argj = cache ? cache + size_t(j) * this->out_size_ : nullptr;
    for (int oy = 0; oy < ho; ++oy) {
      for (int ox = 0; ox < wo; ++ox) {
        const size_t o = (size_t(oy) * wo + ox) * c;
        const S* first = xj + (size_t(oy * stride_) * in_.w + ox * stride_) * c;
        S* out = yj + o;
        std::memcpy(out, first, sizeof(S) * c);
        for (int c0 = 0; c0 < c; c0 += kChunk) {
          const int len = std::min(kChunk, c - c0);
          S arg_buf[kChunk] = {};
          S* arg = argj ? arg_buf : nullptr;
          S* best = out + c0;
          // Strictly greater: ties keep the first maximum in window order.
          for (int e = 1; e < k_ * k_; ++e) {
            keep_max(first + (size_t(e / k_) * in_.w + e % k_) * c + c0, S(e), len, best, arg);
          }
          if (argj) std::memcpy(argj + o + c0, arg_buf, sizeof(S) * len);
        }
      }
    }
  }
}

// The gradient goes to the window element forward kept, whose window index the cache
// holds. Windows that tile the input are written once each (no zero fill, no read of x).
template <typename S>
void MaxPool2d<S>::backward(const S* params, const S* x, const S* y, const S* cache, const S* dy,
                            S* dx, S* grads, S* scratch, int n) const {
  if (dx == nullptr) return;
  const int c = in_.c, ho = this->out_shape_.h, wo = this->out_shape_.w;
  const bool disjoint = stride_ >= k_;
  const bool covers = stride_ == k_ && ho * k_ == in_.h && wo * k_ == in_.w;
  if (!covers) std::fill(dx, dx + size_t(n) * this->in_size_, S(0));
  for (int j = 0; j < n; ++j) {
    const S* argj = cache + size_t(j) * this->out_size_;
    const S* dyj = dy + size_t(j) * this->out_size_;
    S* dxj = dx + size_t(j) * this->in_size_;
    for (int oy = 0; oy < ho; ++oy) {
      for (int ox = 0; ox < wo; ++ox) {
        const size_t o = (size_t(oy) * wo + ox) * c;
        S* first = dxj + (size_t(oy * stride_) * in_.w + ox * stride_) * c;
        const S* arg = argj + o;
        const S* g = dyj + o;
        for (int e = 0; e < k_ * k_; ++e) {
          S* d = first + (size_t(e / k_) * in_.w + e % k_) * c;
          route_gradient(arg, g, S(e), c, disjoint, d);
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// Relu

template <typename S>
Relu<S>::Relu(Shape in) {
  this->in_size_ = this->out_size_ = in.size();
  this->out_shape_ = in;
}

template <typename S>
void Relu<S>::forward(const S* params, const S* x, S* y, S* cache, int n) const {
  const Eigen::Index m = Eigen::Index(this->out_size_) * n;
  VecMap<S>(y, m) = CVecMap<S>(x, m).cwiseMax(S(0));
}

template <typename S>
void Relu<S>::backward(const S* params, const S* x, const S* y, const S* cache, const S* dy, S* dx,
                       S* grads, S* scratch, int n) const {
  if (dx == nullptr) return;
  const Eigen::Index m = Eigen::Index(this->out_size_) * n;
  CVecMap<S> out(y, m);
  VecMap<S>(dx, m) = (out.array() > S(0)).select(CVecMap<S>(dy, m), S(0));
}

// ---------------------------------------------------------------------------------------
// Linear

template <typename S>
Linear<S>::Linear(int in, int out) {
  this->in_size_ = in;
  this->out_size_ = out;
  this->out_shape_ = {out, 1, 1};
}

template <typename S>
void Linear<S>::declare(ParamLayout& layout, const std::string& prefix) {
  w_ = layout.add_weight(prefix + ".weight", size_t(this->out_size_) * this->in_size_,
                         this->in_size_, this->out_size_);
  b_ = layout.add_bias(prefix + ".bias", this->out_size_);
}

template <typename S>
std::vector<GemmShape> Linear<S>::gemms(int n, bool backward, bool with_dx) const {
  const int in = this->in_size_, out = this->out_size_;
  if (!backward) return {{out, n, in}};
  std::vector<GemmShape> g{{out, in, n}};
  if (with_dx) g.push_back({in, n, out});
  return g;
}

template <typename S>
void Linear<S>::forward(const S* params, const S* x, S* y, S* cache, int n) const {
  const int in = this->in_size_, out = this->out_size_;
  CMatMap<S> w(params + w_, out, in);
  CVecMap<S> b(params + b_, out);
  if (n == 1) {
    VecMap<S> yv(y, out);
    yv.noalias() = w * CVecMap<S>(x, in);
    yv += b;
    return;
  }
  MatMap<S> ym(y, out, n);
  ym.noalias() = w * CMatMap<S>(x, in, n);
  ym.colwise() += b;
}

template <typename S>
void Linear<S>::backward(const S* params, const S* x, const S* y, const S* cache, const S* dy,
                         S* dx, S* grads, S* scratch, int n) const {
  const int in = this->in_size_, out = this->out_size_;
  CMatMap<S> d_out(dy, out, n);
  MatMap<S>(grads + w_, out, in).noalias() += d_out * CMatMap<S>(x, in, n).transpose();
  VecMap<S>(grads + b_, out) += d_out.rowwise().sum();
  if (dx == nullptr) return;
  MatMap<S>(dx, in, n).noalias() = CMatMap<S>(params + w_, out, in).transpose() * d_out;
}

// ---------------------------------------------------------------------------------------
// LstmCell

template <typename S>
void LstmCell<S>::declare(ParamLayout& layout, const std::string& prefix) {
  // Glorot over the gate matrix as a whole: fan_in = I + H inputs, fan_out = 4H gates.
  w_ = layout.add_weight(prefix + ".weight", size_t(4) * hidden_ * (in_ + hidden_), in_ + hidden_,
                         4 * hidden_);
  b_ = layout.add_bias(prefix + ".bias", size_t(4) * hidden_);
}

template <typename S>
std::vector<GemmShape> LstmCell<S>::gemms(int T, bool backward, bool with_dx, int n) const {
  const int H = hidden_, I = in_;
  if (!backward) return {{4 * H, n, I + H}};
  // T - 1 recurrent products dh = W_hh^T dz, then the weight and input gradients.
  std::vector<GemmShape> g(size_t(std::max(T - 1, 0)), GemmShape{H, n, 4 * H});
  g.push_back({4 * H, I + H, T * n});
  if (with_dx) g.push_back({I, T * n, 4 * H});
  return g;
}

template <typename S>
void LstmCell<S>::forward(const S* params, const S* xh, const S* c_prev, S* gates, S* c, S* tanh_c,
                          S* h, int n) const {
  const int H = hidden_;
  CMatMap<S> w(params + w_, 4 * H, in_ + H);
  MatMap<S> z(gates, 4 * H, n);
  // One episode takes Eigen's matrix-vector kernel, as A3C always has (its bits).
  if (n == 1) {
    VecMap<S>(gates, 4 * H).noalias() = w * CVecMap<S>(xh, in_ + H);
  } else {
    z.noalias() = w * CMatMap<S>(xh, in_ + H, n);
  }
  z.colwise() += CVecMap<S>(params + b_, 4 * H);
  auto zi = z.topRows(H).array();
  auto zf = z.middleRows(H, H).array();
  auto zg = z.middleRows(2 * H, H).array();
  auto zo = z.bottomRows(H).array();
  // Sigmoid as 1 / (1 + exp(-z)); exp(-z) may overflow to inf for very negative z, which
  // still gives the correct limit 0.
  zi = (S(1) + (-zi).exp()).inverse();
  zf = (S(1) + (-zf).exp()).inverse();
  zg = zg.tanh();
  zo = (S(1) + (-zo).exp()).inverse();
  MatMap<S> cv(c, H, n), tc(tanh_c, H, n);
  cv.array() = zf * CMatMap<S>(c_prev, H, n).array() + zi * zg;
  tc.array() = cv.array().tanh();
  MatMap<S>(h, H, n).array() = zo * tc.array();
}

template <typename S>
void LstmCell<S>::backward(const S* params, int T, const S* xh, const S* c_prev, const S* gates,
                           const S* tanh_c, const S* dh, S* dz, S* dx, S* grads, int n,
                           const uint8_t* starts) const {
  const int H = hidden_, I = in_;
  const size_t cols = size_t(T) * n;
  CMatMap<S> w(params + w_, 4 * H, I + H);
  // dz holds 4H x (T n) gate gradients followed by 2H x n of carried state gradients.
  MatMap<S> dh_next(dz + size_t(4) * H * cols, H, n);
  MatMap<S> dc_next(dz + size_t(4) * H * cols + size_t(H) * n, H, n);
  dh_next.setZero();
  dc_next.setZero();
  for (int t = T - 1; t >= 0; --t) {
    const size_t col = size_t(t) * n;
    CMatMap<S> g(gates + 4 * H * col, 4 * H, n);
    auto i = g.topRows(H).array();
    auto f = g.middleRows(H, H).array();
    auto gg = g.middleRows(2 * H, H).array();
    auto o = g.bottomRows(H).array();
    auto tc = CMatMap<S>(tanh_c + H * col, H, n).array();
    auto cp = CMatMap<S>(c_prev + H * col, H, n).array();
    MatMap<S> d(dz + 4 * H * col, 4 * H, n);
    dh_next.array() += CMatMap<S>(dh + H * col, H, n).array();
    auto dhv = dh_next.array();
    dc_next.array() += dhv * o * (S(1) - tc * tc);
    auto dc = dc_next.array();
    d.topRows(H).array() = dc * gg * i * (S(1) - i);
    d.middleRows(H, H).array() = dc * cp * f * (S(1) - f);
    d.middleRows(2 * H, H).array() = dc * i * (S(1) - gg * gg);
    d.bottomRows(H).array() = dhv * tc * o * (S(1) - o);
    dc_next.array() *= f;
    if (t == 0) break;
    if (n == 1) {
      VecMap<S>(dh_next.data(), H).noalias() =
          w.rightCols(H).transpose() * CVecMap<S>(d.data(), 4 * H);
    } else {
      dh_next.noalias() = w.rightCols(H).transpose() * d;
    }
    if (starts == nullptr) continue;
    for (int j = 0; j < n; ++j) {
      if (!starts[col + j]) continue;
      dh_next.col(j).setZero();
      dc_next.col(j).setZero();
    }
  }
  CMatMap<S> d_gates(dz, 4 * H, cols);
  MatMap<S>(grads + w_, 4 * H, I + H).noalias() +=
      d_gates * CMatMap<S>(xh, I + H, cols).transpose();
  VecMap<S>(grads + b_, 4 * H) += d_gates.rowwise().sum();
  if (dx != nullptr) MatMap<S>(dx, I, cols).noalias() = w.leftCols(I).transpose() * d_gates;
}

// ---------------------------------------------------------------------------------------
// Policy-head helpers

template <typename S>
void log_softmax(const S* logits, int n, S* out) {
  const S m = *std::max_element(logits, logits + n);
  S sum = 0;
  for (int a = 0; a < n; ++a) sum += std::exp(logits[a] - m);
  const S lse = m + std::log(sum);
  for (int a = 0; a < n; ++a) out[a] = logits[a] - lse;
}

template <typename S>
S softmax_entropy(const S* logits, int n, S* grad) {
  S lp[kMaxActions];
  log_softmax(logits, n, lp);
  S h = 0;
  for (int a = 0; a < n; ++a) h -= std::exp(lp[a]) * lp[a];
  if (grad != nullptr) {
    for (int a = 0; a < n; ++a) grad[a] = -std::exp(lp[a]) * (lp[a] + h);
  }
  return h;
}

template <typename S>
int sample_action(const S* logits, int n, Rng& rng) {
  const S m = *std::max_element(logits, logits + n);
  double sum = 0;
  for (int a = 0; a < n; ++a) sum += std::exp(double(logits[a] - m));
  double u = rng.uniform01() * sum;
  for (int a = 0; a < n; ++a) {
    u -= std::exp(double(logits[a] - m));
    if (u < 0) return a;
  }
  return n - 1;
}

template <typename S>
int argmax_action(const S* logits, int n) {
  return int(std::max_element(logits, logits + n) - logits);
}

#define ADVAT_NN_INSTANTIATE(S)                       \
  template void ParamLayout::init<S>(S*, Rng&) const; \
  template class Conv2d<S>;                           \
  template class MaxPool2d<S>;                        \
  template class Relu<S>;                             \
  template class Linear<S>;                           \
  template class LstmCell<S>;                         \
  template void log_softmax<S>(const S*, int, S*);    \
  template S softmax_entropy<S>(const S*, int, S*);   \
  template int sample_action<S>(const S*, int, Rng&); \
  template int argmax_action<S>(const S*, int);
ADVAT_NN_INSTANTIATE(float)
ADVAT_NN_INSTANTIATE(double)
#undef ADVAT_NN_INSTANTIATE

}  // namespace advat::a3c::nn
