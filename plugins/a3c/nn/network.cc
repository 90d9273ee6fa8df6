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
      case LayerSpec::Kind::kConv:
        if (shape.h + 2 * l.padding < l.kernel || shape.w + 2 * l.padding < l.kernel) {
          throw Error(fmt::format(
              "{}network spec: conv kernel {} with padding {} does not fit its input {}", l.where,
              l.kernel, l.padding, shape_text(shape)));
        }
        layer = std::make_unique<Conv2d<S>>(shape, l.size, l.kernel, l.stride, l.padding);
        break;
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
std::vector<LayerCost> Network<S>::layer_costs(int T) const {
  std::vector<LayerCost> rows;
  for (size_t i = 0; i < encoder_.size(); ++i) {
    const Layer<S>& l = *encoder_[i];
    rows.push_back({fmt::format("encoder.{}.{}", i, l.kind()), l.gemms(n_in_, false, false),
                    l.gemms(n_in_ * T, true, i > 0)});
  }
  for (size_t i = 0; i < body_.size(); ++i) {
    const Layer<S>& l = *body_[i];
    rows.push_back({fmt::format("body.{}.{}", i, l.kind()), l.gemms(1, false, false),
                    l.gemms(T, true, i > 0 || !encoder_.empty())});
  }
  if (tracker_aware_)
    rows.push_back(
        {"tracker_action.fc", embed_->gemms(1, false, false), embed_->gemms(T, true, false)});
  if (lstm_) rows.push_back({"lstm", lstm_->gemms(1, false, false), lstm_->gemms(T, true, true)});
  LayerCost heads{"heads", {}, {}};
  for (const Linear<S>* h : {policy_.get(), value_.get(), trp_.get()}) {
    if (h == nullptr) continue;
    for (const GemmShape& g : h->gemms(1, false, false)) heads.forward.push_back(g);
    for (const GemmShape& g : h->gemms(T, true, true)) heads.backward.push_back(g);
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
Rollout<S> Network<S>::make_rollout(int max_steps) const {
  if (max_steps < 1) throw std::invalid_argument("make_rollout: max_steps must be >= 1");
  Rollout<S> ro;
  const size_t cap = max_steps;
  ro.capacity_ = max_steps;
  ro.input_.assign(n_in_ * io_.observation.size() * cap, S(0));
  for (const auto& l : encoder_) {
    ro.enc_out_.emplace_back(n_in_ * l->out_size() * cap, S(0));
    ro.enc_cache_.emplace_back(n_in_ * l->cache_size() * (l->backward_uses_cache() ? cap : 1),
                               S(0));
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
    ro.cs_.assign(h * (cap + 1), S(0));
    ro.gates_.assign(4 * h * cap, S(0));
    ro.tanh_c_.assign(h * cap, S(0));
    ro.h_.assign(h * cap, S(0));
    ro.dz_.assign(4 * h * cap + 2 * h, S(0));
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
StepOutput<S> Network<S>::forward_at(const S* params, const StepInput<S>& in, LstmState<S>& state,
                                     Rollout<S>& ro, int t, bool record) const {
  const int n = n_in_;
  const int obs = io_.observation.size();
  S* input = ro.input_.data() + size_t(t) * n * obs;
  copy_observation(in.observation, input);
  if (tracker_aware_) {
    if (in.tracker_observation == nullptr || in.tracker_action < 0 ||
        in.tracker_action >= io_.tracker_num_actions) {
      throw std::invalid_argument(
          "tracker-aware network needs the tracker's observation and a "
          "valid tracker action");
    }
    copy_observation(in.tracker_observation, input + obs);
  }
  LayerTimes* prof = ro.profile_;
  int row = 0;
  const S* x = input;
  for (size_t l = 0; l < encoder_.size(); ++l, ++row) {
    const Layer<S>& layer = *encoder_[l];
    S* y = ro.enc_out_[l].data() + size_t(t) * n * layer.out_size();
    // Step t's slot when backward will read it; else forward's one-step workspace, if any.
    S* cache = nullptr;
    if (layer.backward_uses_cache()) {
      if (record || layer.forward_uses_cache())
        cache = ro.enc_cache_[l].data() + size_t(t) * n * layer.cache_size();
    } else if (layer.forward_uses_cache()) {
      cache = ro.enc_cache_[l].data();
    }
    timed(prof, false, row, [&] { layer.forward(params, x, y, cache, n); });
    x = y;
  }
  // The n feature vectors of this step are adjacent columns, so they already are their
  // concatenation [own; tracker].
  for (size_t l = 0; l < body_.size(); ++l, ++row) {
    S* y = ro.body_out_[l].data() + size_t(t) * body_[l]->out_size();
    timed(prof, false, row, [&] { body_[l]->forward(params, x, y, nullptr, 1); });
    x = y;
  }
  if (tracker_aware_) {
    S* sum = ro.sum_.data() + size_t(t) * body_size_;
    timed(prof, false, row++, [&] {
      S* onehot = ro.onehot_.data() + size_t(t) * io_.tracker_num_actions;
      std::fill(onehot, onehot + io_.tracker_num_actions, S(0));
      onehot[in.tracker_action] = 1;
      S* e = ro.embed_.data() + size_t(t) * body_size_;
      embed_->forward(params, onehot, e, nullptr, 1);
      VecMap<S>(sum, body_size_) = CVecMap<S>(x, body_size_) + CVecMap<S>(e, body_size_);
    });
    x = sum;
  }
  if (lstm_) {
    const int h = lstm_->hidden();
    S* hout = ro.h_.data() + size_t(t) * h;
    timed(prof, false, row++, [&] {
      S* xh = ro.xh_.data() + size_t(t) * (body_size_ + h);
      std::memcpy(xh, x, sizeof(S) * body_size_);
      std::memcpy(xh + body_size_, state.h.data(), sizeof(S) * h);
      S* c_prev = ro.cs_.data() + size_t(t) * h;
      std::memcpy(c_prev, state.c.data(), sizeof(S) * h);
      lstm_->forward(params, xh, c_prev, ro.gates_.data() + size_t(t) * 4 * h, c_prev + h,
                     ro.tanh_c_.data() + size_t(t) * h, hout);
      std::memcpy(state.h.data(), hout, sizeof(S) * h);
      std::memcpy(state.c.data(), c_prev + h, sizeof(S) * h);
    });
    x = hout;
  }
  StepOutput<S> out;
  S* logits = ro.logits_.data() + size_t(t) * io_.num_actions;
  timed(prof, false, row, [&] {
    policy_->forward(params, x, logits, nullptr, 1);
    value_->forward(params, x, ro.values_.data() + t, nullptr, 1);
    if (trp_) trp_->forward(params, x, ro.trp_.data() + t, nullptr, 1);
  });
  out.logits = logits;
  out.value = ro.values_[t];
  if (trp_) out.trp = ro.trp_[t];
  return out;
}

template <typename S>
StepOutput<S> Network<S>::step(const S* params, const StepInput<S>& in, LstmState<S>& state,
                               Rollout<S>& ro) const {
  if (ro.size_ >= ro.capacity_) {
    throw std::length_error(
        fmt::format("rollout full ({} steps): run backward and clear() it", ro.capacity_));
  }
  StepOutput<S> out = forward_at(params, in, state, ro, ro.size_, true);
  ++ro.size_;
  return out;
}

template <typename S>
StepOutput<S> Network<S>::infer(const S* params, const StepInput<S>& in, LstmState<S>& state,
                                Rollout<S>& scratch) const {
  scratch.size_ = 0;
  return forward_at(params, in, state, scratch, 0, false);
}

template <typename S>
void Network<S>::backward(const S* params, Rollout<S>& ro, const S* d_logits, const S* d_values,
                          const S* d_trp, S* grads) const {
  const int T = ro.size_;
  if (T == 0) return;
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
      lstm_->backward(params, T, ro.xh_.data(), ro.cs_.data(), ro.gates_.data(), ro.tanh_c_.data(),
                      ga, ro.dz_.data(), gb, grads);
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
