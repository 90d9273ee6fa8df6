#include "a3c/nn/network.h"

#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "advat/error.h"

namespace advat::a3c::nn {

namespace {

std::string shape_text(Shape s) {
  return s.h == 1 && s.w == 1 ? fmt::format("{}", s.c) : fmt::format("{}x{}x{}", s.c, s.h, s.w);
}

size_t block_params(const ParamLayout& layout, size_t first_block) {
  size_t n = 0;
  for (size_t i = first_block; i < layout.blocks().size(); ++i) n += layout.blocks()[i].size;
  return n;
}

double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Runs f, adding its thread CPU time to row `row` of *p (forward or backward) if p is set.
template <typename F>
void timed(LayerTimes* p, bool backward, int row, F&& f) {
  if (p == nullptr) {
    f();
    return;
  }
  const double t0 = thread_seconds();
  f();
  (backward ? p->backward : p->forward)[row] += thread_seconds() - t0;
}

// The most values one layer may hold or produce: its weights, its output, a conv's unrolled
// input (kernel^2 x channels x positions). Above every shipped spec even on the 3D world's
// largest image (512x512 RGB: tracker_3d's first conv unrolls 19.7M values), far below what
// would exhaust memory or overflow an int: a spec asking for more is refused, its entry
// named, before anything is allocated.
constexpr int64_t kMaxLayerValues = int64_t(1) << 26;

// And all layers together: the weights are held four times (with Adam's moments).
constexpr int64_t kMaxWeights = int64_t(1) << 28;

void check_size(int64_t n, const std::string& where, const char* what) {
  if (n > kMaxLayerValues)
    throw Error(fmt::format("{}network spec: {} would be {} values, more than the limit {}", where,
                            what, n, kMaxLayerValues));
}

}  // namespace

template <typename S>
void Rollout<S>::set_profile(LayerTimes* times) {
  profile_ = times;
  if (times == nullptr) return;
  times->forward.assign(profile_rows_, 0.0);
  times->backward.assign(profile_rows_, 0.0);
}

template <typename S>
Network<S>::Network(const NetSpec& spec, const NetIo& io) : io_(io) {
  const std::string src = spec.source.empty() ? "network spec" : spec.source;
  if (io.observation.size() <= 0) {
    throw Error(fmt::format("{}: observation shape {} is empty", src, shape_text(io.observation)));
  }
  if (io.num_actions < 1 || io.num_actions > kMaxActions) {
    throw Error(
        fmt::format("{}: num_actions {} out of range [1, {}]", src, io.num_actions, kMaxActions));
  }
  tracker_aware_ = spec.tracker_aware;
  n_in_ = tracker_aware_ ? 2 : 1;
  if (tracker_aware_ && (io.tracker_num_actions < 1 || io.tracker_num_actions > kMaxActions)) {
    throw Error(fmt::format("{}: tracker_aware needs the tracker's action count, got {}", src,
                            io.tracker_num_actions));
  }
  per_step_max_ = n_in_ * io.observation.size();

  Shape shape = io.observation;
  bool flat = false;
  for (size_t i = 0; i < spec.encoder.size(); ++i) {
    const LayerSpec& l = spec.encoder[i];
    const std::string name = fmt::format("encoder.{}.{}", i, kind_name(l.kind));
    std::unique_ptr<Layer<S>> layer;
    if ((l.kind == LayerSpec::Kind::kConv || l.kind == LayerSpec::Kind::kMaxPool) && flat) {
      throw Error(fmt::format("{}network spec: {} after fc: its input is flat, not an image",
                              l.where, kind_name(l.kind)));
    }
    switch (l.kind) {
      case LayerSpec::Kind::kConv: {
        if (shape.h + 2 * l.padding < l.kernel || shape.w + 2 * l.padding < l.kernel) {
          throw Error(fmt::format(
              "{}network spec: conv kernel {} with padding {} does not fit its input {}", l.where,
              l.kernel, l.padding, shape_text(shape)));
        }
        const int64_t patch = int64_t(l.kernel) * l.kernel * shape.c;
        const int64_t positions = (int64_t(shape.h + 2 * l.padding - l.kernel) / l.stride + 1) *
                                  (int64_t(shape.w + 2 * l.padding - l.kernel) / l.stride + 1);
        check_size(patch * l.size, l.where, "its weights");
        check_size(positions * l.size, l.where, "its output");
        check_size(patch * positions, l.where, "its unrolled input");
        layer = std::make_unique<Conv2d<S>>(shape, l.size, l.kernel, l.stride, l.padding);
        break;
      }
      case LayerSpec::Kind::kMaxPool:
        if (shape.h < l.kernel || shape.w < l.kernel) {
          throw Error(fmt::format("{}network spec: maxpool kernel {} does not fit its input {}",
                                  l.where, l.kernel, shape_text(shape)));
        }
        layer = std::make_unique<MaxPool2d<S>>(shape, l.kernel, l.stride);
        break;
      case LayerSpec::Kind::kRelu:
        layer = std::make_unique<Relu<S>>(shape);
        break;
      case LayerSpec::Kind::kFc:
        check_size(int64_t(shape.size()) * l.size, l.where, "its weights");
        layer = std::make_unique<Linear<S>>(shape.size(), l.size);
        flat = true;
        break;
    }
    layer->declare(layout_, name);
    shape = layer->out_shape();
    per_step_max_ = std::max(per_step_max_, n_in_ * layer->out_size());
    scratch_size_ = std::max(scratch_size_, layer->scratch_size());
    encoder_.push_back(std::move(layer));
  }
  feature_size_ = shape.size();

  int x = n_in_ * feature_size_;  // the concatenation of all observations' features
  for (size_t i = 0; i < spec.body.size(); ++i) {
    const LayerSpec& l = spec.body[i];
    std::unique_ptr<Layer<S>> layer;
    if (l.kind == LayerSpec::Kind::kFc) {
      check_size(int64_t(x) * l.size, l.where, "its weights");
      layer = std::make_unique<Linear<S>>(x, l.size);
    } else {
      layer = std::make_unique<Relu<S>>(Shape{x, 1, 1});
    }
    layer->declare(layout_, fmt::format("body.{}.{}", i, kind_name(l.kind)));
    x = layer->out_size();
    per_step_max_ = std::max(per_step_max_, x);
    body_.push_back(std::move(layer));
  }
  body_size_ = x;
  if (tracker_aware_) {
    embed_ = std::make_unique<Linear<S>>(io.tracker_num_actions, body_size_);
    embed_->declare(layout_, "tracker_action.fc");
  }
  int top = body_size_;
  if (spec.lstm > 0) {
    check_size(int64_t(4) * spec.lstm * (int64_t(body_size_) + spec.lstm), src + ": ",
               "the LSTM's weights");
    lstm_ = std::make_unique<LstmCell<S>>(body_size_, spec.lstm);
    lstm_->declare(layout_, "lstm");
    top = spec.lstm;
  }
  per_step_max_ = std::max({per_step_max_, top, io.num_actions});
  policy_ = std::make_unique<Linear<S>>(top, io.num_actions);
  policy_->declare(layout_, "policy.fc");
  value_ = std::make_unique<Linear<S>>(top, 1);
  value_->declare(layout_, "value.fc");
  if (spec.trp) {
    trp_ = std::make_unique<Linear<S>>(top, 1);
    trp_->declare(layout_, "trp.fc");
  }
  if (int64_t(layout_.size()) > kMaxWeights)
    throw Error(fmt::format("{}: the network would have {} weights, more than the limit {}", src,
                            layout_.size(), kMaxWeights));
}

template <typename S>
int Network<S>::lstm_input_size() const {
  return body_size_;
}

template <typename S>
std::string Network<S>::summary() const {
  std::string s;
  auto line = [&](const std::string& name, const std::string& in, const std::string& out) {
    s += fmt::format("{:<22} {:>10} -> {}\n", name, in, out);
  };
  Shape shape = io_.observation;
  for (size_t i = 0; i < encoder_.size(); ++i) {
    line(fmt::format("encoder.{}.{}", i, encoder_[i]->kind()), shape_text(shape),
         shape_text(encoder_[i]->out_shape()));
    shape = encoder_[i]->out_shape();
  }
  if (tracker_aware_)
    line("concat(own, tracker)", shape_text(shape), std::to_string(2 * feature_size_));
  int x = n_in_ * feature_size_;
  for (size_t i = 0; i < body_.size(); ++i) {
    line(fmt::format("body.{}.{}", i, body_[i]->kind()), std::to_string(x),
         std::to_string(body_[i]->out_size()));
    x = body_[i]->out_size();
  }
  if (tracker_aware_)
    line("+ tracker_action.fc", std::to_string(io_.tracker_num_actions), std::to_string(x));
  if (lstm_) line("lstm", std::to_string(x), std::to_string(lstm_->hidden()));
  s += fmt::format("heads: policy {}, value 1{}; {} parameters\n", io_.num_actions,
                   trp_ ? ", trp 1" : "", block_params(layout_, 0));
  return s;
}

template <typename S>
std::vector<LayerCost> Network<S>::layer_costs(int T, int batch) const {
  std::vector<LayerCost> rows;
  const int B = batch, TB = T * batch;
  for (size_t i = 0; i < encoder_.size(); ++i) {
    const Layer<S>& l = *encoder_[i];
    rows.push_back({fmt::format("encoder.{}.{}", i, l.kind()), l.gemms(n_in_ * B, false, false),
                    l.gemms(n_in_ * TB, true, i > 0)});
  }
  for (size_t i = 0; i < body_.size(); ++i) {
    const Layer<S>& l = *body_[i];
    rows.push_back({fmt::format("body.{}.{}", i, l.kind()), l.gemms(B, false, false),
                    l.gemms(TB, true, i > 0 || !encoder_.empty())});
  }
  if (tracker_aware_)
    rows.push_back(
        {"tracker_action.fc", embed_->gemms(B, false, false), embed_->gemms(TB, true, false)});
  if (lstm_)
    rows.push_back({"lstm", lstm_->gemms(1, false, false, B), lstm_->gemms(T, true, true, B)});
  LayerCost heads{"heads", {}, {}};
  for (const Linear<S>* h : {policy_.get(), value_.get(), trp_.get()}) {
    if (h == nullptr) continue;
    for (const GemmShape& g : h->gemms(B, false, false)) heads.forward.push_back(g);
    for (const GemmShape& g : h->gemms(TB, true, true)) heads.backward.push_back(g);
  }
  rows.push_back(heads);
  return rows;
}

template <typename S>
LstmState<S> Network<S>::make_state() const {
  LstmState<S> st;
  const int h = lstm_ ? lstm_->hidden() : 0;
  st.h = Vec<S>::Zero(h);
  st.c = Vec<S>::Zero(h);
  return st;
}

template <typename S>
BatchState<S> Network<S>::make_batch_state(int batch) const {
  if (batch < 1) throw std::invalid_argument("make_batch_state: batch must be >= 1");
  const int h = lstm_ ? lstm_->hidden() : 0;
  return BatchState<S>{Mat<S>::Zero(h, batch), Mat<S>::Zero(h, batch)};
}

template <typename S>
Rollout<S> Network<S>::make_rollout(int max_steps, int batch) const {
  if (max_steps < 1) throw std::invalid_argument("make_rollout: max_steps must be >= 1");
  if (batch < 1) throw std::invalid_argument("make_rollout: batch must be >= 1");
  Rollout<S> ro;
  // Every per-step buffer holds batch columns per step: size them in columns.
  const size_t cap = size_t(max_steps) * batch;
  ro.capacity_ = max_steps;
  ro.batch_ = batch;
  ro.input_.assign(n_in_ * io_.observation.size() * cap, S(0));
  ro.starts_.assign(cap, 0);
  for (const auto& l : encoder_) {
    ro.enc_out_.emplace_back(n_in_ * l->out_size() * cap, S(0));
    ro.enc_cache_.emplace_back(
        n_in_ * l->cache_size() * (l->backward_uses_cache() ? cap : size_t(batch)), S(0));
  }
  for (const auto& l : body_) ro.body_out_.emplace_back(l->out_size() * cap, S(0));
  if (tracker_aware_) {
    ro.onehot_.assign(io_.tracker_num_actions * cap, S(0));
    ro.embed_.assign(body_size_ * cap, S(0));
    ro.sum_.assign(body_size_ * cap, S(0));
  }
  if (lstm_) {
    const size_t h = lstm_->hidden(), xh = body_size_ + h;
    ro.xh_.assign(xh * cap, S(0));
    ro.cs_.assign(h * (cap + batch), S(0));
    ro.gates_.assign(4 * h * cap, S(0));
    ro.tanh_c_.assign(h * cap, S(0));
    ro.h_.assign(h * cap, S(0));
    ro.dz_.assign(4 * h * cap + 2 * h * batch, S(0));
  }
  const size_t a = io_.num_actions;
  ro.logits_.assign(a * cap, S(0));
  ro.d_logits_.assign(a * cap, S(0));
  ro.values_.assign(cap, S(0));
  ro.d_values_.assign(cap, S(0));
  ro.trp_.assign(cap, S(0));
  ro.d_trp_.assign(cap, S(0));
  ro.grad_a_.assign(per_step_max_ * cap, S(0));
  ro.grad_b_.assign(per_step_max_ * cap, S(0));
  ro.scratch_.assign(scratch_size_, S(0));
  ro.profile_rows_ = int(layer_costs(1).size());
  return ro;
}

template <typename S>
void Network<S>::copy_observation(const S* chw, S* hwc) const {
  const Shape s = io_.observation;
  if (s.c == 1) {
    std::memcpy(hwc, chw, sizeof(S) * s.size());
    return;
  }
  for (int c = 0; c < s.c; ++c) {
    for (int p = 0; p < s.h * s.w; ++p) hwc[p * s.c + c] = chw[c * s.h * s.w + p];
  }
}

template <typename S>
const S* Network<S>::lstm_input(const Rollout<S>& ro) const {
  if (tracker_aware_) return ro.sum_.data();
  if (!body_.empty()) return ro.body_out_.back().data();
  if (!encoder_.empty()) return ro.enc_out_.back().data();
  return ro.input_.data();
}

template <typename S>
BatchOutput<S> Network<S>::forward_at(const S* params, const BatchInput<S>& in, S* h, S* c,
                                      Rollout<S>& ro, int t, bool record) const {
  const int B = ro.batch_, n = n_in_ * B;
  const size_t col = size_t(t) * B;  // this step's first column
  const int obs = io_.observation.size();
  if (tracker_aware_ && (in.tracker_observation == nullptr || in.tracker_action == nullptr)) {
    throw std::invalid_argument(
        "tracker-aware network needs the tracker's observation and a valid tracker action");
  }
  // Episode j's observations are columns n_in j, n_in j + 1 of the step: the encoder's
  // outputs of one episode are adjacent and so already their concatenation [own; tracker].
  S* input = ro.input_.data() + col * n_in_ * obs;
  for (int j = 0; j < B; ++j) {
    copy_observation(in.observation + size_t(j) * obs, input + size_t(j) * n_in_ * obs);
    if (!tracker_aware_) continue;
    const int a = in.tracker_action[j];
    if (a < 0 || a >= io_.tracker_num_actions) {
      throw std::invalid_argument(
          "tracker-aware network needs the tracker's observation and a valid tracker action");
    }
    copy_observation(in.tracker_observation + size_t(j) * obs,
                     input + (size_t(j) * n_in_ + 1) * obs);
  }
  LayerTimes* prof = ro.profile_;
  int row = 0;
  const S* x = input;
  for (size_t l = 0; l < encoder_.size(); ++l, ++row) {
    const Layer<S>& layer = *encoder_[l];
    S* y = ro.enc_out_[l].data() + col * n_in_ * layer.out_size();
    // Step t's slot when backward will read it; else forward's one-step workspace, if any.
    S* cache = nullptr;
    if (layer.backward_uses_cache()) {
      if (record || layer.forward_uses_cache())
        cache = ro.enc_cache_[l].data() + col * n_in_ * layer.cache_size();
    } else if (layer.forward_uses_cache()) {
      cache = ro.enc_cache_[l].data();
    }
    timed(prof, false, row, [&] { layer.forward(params, x, y, cache, n); });
    x = y;
  }
  for (size_t l = 0; l < body_.size(); ++l, ++row) {
    S* y = ro.body_out_[l].data() + col * body_[l]->out_size();
    timed(prof, false, row, [&] { body_[l]->forward(params, x, y, nullptr, B); });
    x = y;
  }
  if (tracker_aware_) {
    S* sum = ro.sum_.data() + col * body_size_;
    timed(prof, false, row++, [&] {
      const int A = io_.tracker_num_actions;
      S* onehot = ro.onehot_.data() + col * A;
      std::fill(onehot, onehot + size_t(A) * B, S(0));
      for (int j = 0; j < B; ++j) onehot[size_t(j) * A + in.tracker_action[j]] = 1;
      S* e = ro.embed_.data() + col * body_size_;
      embed_->forward(params, onehot, e, nullptr, B);
      MatMap<S>(sum, body_size_, B) = CMatMap<S>(x, body_size_, B) + CMatMap<S>(e, body_size_, B);
    });
    x = sum;
  }
  uint8_t* starts = ro.starts_.data() + col;
  for (int j = 0; j < B; ++j) starts[j] = in.episode_start != nullptr && in.episode_start[j];
  if (lstm_) {
    const int H = lstm_->hidden(), X = body_size_ + H;
    S* hout = ro.h_.data() + col * H;
    timed(prof, false, row++, [&] {
      S* xh = ro.xh_.data() + col * X;
      S* c_prev = ro.cs_.data() + col * H;
      for (int j = 0; j < B; ++j) {
        if (starts[j]) {
          std::fill(h + size_t(j) * H, h + size_t(j + 1) * H, S(0));
          std::fill(c + size_t(j) * H, c + size_t(j + 1) * H, S(0));
        }
        std::memcpy(xh + size_t(j) * X, x + size_t(j) * body_size_, sizeof(S) * body_size_);
        std::memcpy(xh + size_t(j) * X + body_size_, h + size_t(j) * H, sizeof(S) * H);
      }
      std::memcpy(c_prev, c, sizeof(S) * H * B);
      S* c_out = c_prev + size_t(H) * B;
      lstm_->forward(params, xh, c_prev, ro.gates_.data() + col * 4 * H, c_out,
                     ro.tanh_c_.data() + col * H, hout, B);
      std::memcpy(h, hout, sizeof(S) * H * B);
      std::memcpy(c, c_out, sizeof(S) * H * B);
    });
    x = hout;
  }
  BatchOutput<S> out;
  S* logits = ro.logits_.data() + col * io_.num_actions;
  timed(prof, false, row, [&] {
    policy_->forward(params, x, logits, nullptr, B);
    value_->forward(params, x, ro.values_.data() + col, nullptr, B);
    if (trp_) trp_->forward(params, x, ro.trp_.data() + col, nullptr, B);
  });
  out.logits = logits;
  out.values = ro.values_.data() + col;
  if (trp_) out.trp = ro.trp_.data() + col;
  return out;
}

template <typename S>
StepOutput<S> Network<S>::forward_one(const S* params, const StepInput<S>& in, LstmState<S>& state,
                                      Rollout<S>& ro, int t, bool record) const {
  if (ro.batch_ != 1)
    throw std::invalid_argument(fmt::format("step: the rollout has batch {}, not 1", ro.batch_));
  const int32_t tracker_action = in.tracker_action;
  BatchInput<S> batch{in.observation, in.tracker_observation,
                      in.tracker_observation ? &tracker_action : nullptr, nullptr};
  const BatchOutput<S> b = forward_at(params, batch, state.h.data(), state.c.data(), ro, t, record);
  return StepOutput<S>{b.logits, b.values[0], b.trp ? b.trp[0] : S(0)};
}

template <typename S>
StepOutput<S> Network<S>::step(const S* params, const StepInput<S>& in, LstmState<S>& state,
                               Rollout<S>& ro) const {
  if (ro.size_ >= ro.capacity_) {
    throw std::length_error(
        fmt::format("rollout full ({} steps): run backward and clear() it", ro.capacity_));
  }
  StepOutput<S> out = forward_one(params, in, state, ro, ro.size_, true);
  ++ro.size_;
  return out;
}

template <typename S>
StepOutput<S> Network<S>::infer(const S* params, const StepInput<S>& in, LstmState<S>& state,
                                Rollout<S>& scratch) const {
  scratch.size_ = 0;
  return forward_one(params, in, state, scratch, 0, false);
}

template <typename S>
BatchOutput<S> Network<S>::step_batch(const S* params, const BatchInput<S>& in,
                                      BatchState<S>& state, Rollout<S>& ro) const {
  if (ro.size_ >= ro.capacity_) {
    throw std::length_error(
        fmt::format("rollout full ({} steps): run backward and clear() it", ro.capacity_));
  }
  if (lstm_ && state.batch() != ro.batch_) {
    throw std::invalid_argument(fmt::format("step_batch: state of batch {}, rollout of batch {}",
                                            state.batch(), ro.batch_));
  }
  BatchOutput<S> out = forward_at(params, in, state.h.data(), state.c.data(), ro, ro.size_, true);
  ++ro.size_;
  return out;
}

template <typename S>
BatchOutput<S> Network<S>::infer_batch(const S* params, const BatchInput<S>& in,
                                       BatchState<S>& state, Rollout<S>& scratch) const {
  if (lstm_ && state.batch() != scratch.batch_) {
    throw std::invalid_argument(fmt::format("infer_batch: state of batch {}, scratch of batch {}",
                                            state.batch(), scratch.batch_));
  }
  scratch.size_ = 0;
  return forward_at(params, in, state.h.data(), state.c.data(), scratch, 0, false);
}

template <typename S>
BatchOutput<S> Network<S>::infer_sub_batch(const S* params, const BatchInput<S>& in, int batch,
                                           S* h, S* c, Rollout<S>& scratch) const {
  if (batch < 1 || batch > scratch.batch_)
    throw std::invalid_argument(fmt::format("infer_sub_batch: {} episodes, scratch of batch {}",
                                            batch, scratch.batch_));
  // Every buffer of scratch holds at least `batch` columns of step 0; forward_at lays them
  // out by scratch.batch_, so narrow it for this call.
  struct Restore {
    Rollout<S>& ro;
    int batch;
    ~Restore() { ro.batch_ = batch; }
  } restore{scratch, scratch.batch_};
  scratch.batch_ = batch;
  scratch.size_ = 0;
  return forward_at(params, in, h, c, scratch, 0, false);
}

template <typename S>
void Network<S>::backward(const S* params, Rollout<S>& ro, const S* d_logits, const S* d_values,
                          const S* d_trp, S* grads) const {
  const int steps = ro.size_, batch = ro.batch_;
  if (steps == 0) return;
  // Every layer but the LSTM sees the rollout as one batch of T = steps x batch columns.
  const int T = steps * batch;
  S* ga = ro.grad_a_.data();
  S* gb = ro.grad_b_.data();
  S* scratch = ro.scratch_.data();
  const int top = lstm_ ? lstm_->hidden() : body_size_;
  const S* top_x = lstm_ ? ro.h_.data() : lstm_input(ro);

  LayerTimes* prof = ro.profile_;
  const int E = int(encoder_.size()), B = int(body_.size());
  const int lstm_row = E + B + (tracker_aware_ ? 1 : 0);
  const int heads_row = lstm_row + (lstm_ ? 1 : 0);

  // Heads: dL/d(top) is the sum over the heads.
  if (trp_ && d_trp == nullptr) throw std::invalid_argument("backward: TRP head needs d_trp");
  timed(prof, true, heads_row, [&] {
    policy_->backward(params, top_x, ro.logits_.data(), nullptr, d_logits, ga, grads, nullptr, T);
    MatMap<S> d_top(ga, top, T);
    value_->backward(params, top_x, ro.values_.data(), nullptr, d_values, gb, grads, nullptr, T);
    d_top += CMatMap<S>(gb, top, T);
    if (trp_) {
      trp_->backward(params, top_x, ro.trp_.data(), nullptr, d_trp, gb, grads, nullptr, T);
      d_top += CMatMap<S>(gb, top, T);
    }
  });
  if (lstm_) {
    timed(prof, true, lstm_row, [&] {
      lstm_->backward(params, steps, ro.xh_.data(), ro.cs_.data(), ro.gates_.data(),
                      ro.tanh_c_.data(), ga, ro.dz_.data(), gb, grads, batch, ro.starts_.data());
    });
    std::swap(ga, gb);
  }
  // ga: dL/d(LSTM input), body_size_ x T. The addition passes it unchanged to both terms.
  if (tracker_aware_) {
    timed(prof, true, E + B, [&] {
      embed_->backward(params, ro.onehot_.data(), ro.embed_.data(), nullptr, ga, nullptr, grads,
                       nullptr, T);
    });
  }
  const S* enc_final = encoder_.empty() ? ro.input_.data() : ro.enc_out_.back().data();
  for (int l = B - 1; l >= 0; --l) {
    const S* x = l == 0 ? enc_final : ro.body_out_[l - 1].data();
    S* dx = (l == 0 && encoder_.empty()) ? nullptr : gb;
    timed(prof, true, E + l, [&] {
      body_[l]->backward(params, x, ro.body_out_[l].data(), nullptr, ga, dx, grads, scratch, T);
    });
    std::swap(ga, gb);
  }
  const int n = n_in_ * T;  // every observation of every step in one batch
  for (int l = E - 1; l >= 0; --l) {
    const S* x = l == 0 ? ro.input_.data() : ro.enc_out_[l - 1].data();
    S* dx = l == 0 ? nullptr : gb;
    timed(prof, true, l, [&] {
      encoder_[l]->backward(params, x, ro.enc_out_[l].data(), ro.enc_cache_[l].data(), ga, dx,
                            grads, scratch, n);
    });
    std::swap(ga, gb);
  }
}

template class Rollout<float>;
template class Rollout<double>;
template class Network<float>;
template class Network<double>;

}  // namespace advat::a3c::nn
