// A Conv-LSTM actor-critic network built from a NetSpec, acting on one episode (A3C, paper
// 4.3) or on B episodes at once with one matrix product per layer (a batched learner), and
// training by BPTT over a rollout of T steps x B episodes. The network holds only its architecture
// and the ParamLayout: parameters and gradients are flat arrays the caller owns (one block each,
// for Hogwild sharing and one-blob checkpoints); activations live in a Rollout the caller
// owns (one per worker). A Network is immutable after construction and may be shared by
// threads; a Rollout and an LstmState may not.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "a3c/nn/layers.h"
#include "a3c/nn/spec.h"
#include "advat/types.h"

namespace advat::a3c::nn {

// What the world decides: the observation shape (C x H x W, row-major CHW as worlds write
// it) and the action counts. tracker_num_actions is needed only for a tracker-aware net.
struct NetIo {
  Shape observation;
  int num_actions = 0;
  int tracker_num_actions = 0;
};

// The LSTM's carried (h, c); empty for a net without LSTM. reset() at episode start.
template <typename S>
struct LstmState {
  Vec<S> h, c;
  void reset() {
    h.setZero();
    c.setZero();
  }
};

template <typename S>
struct StepInput {
  const S* observation = nullptr;          // own observation, CHW
  const S* tracker_observation = nullptr;  // tracker-aware only, CHW, same shape
  int tracker_action = -1;                 // tracker-aware only, the tracker's action now
};

// The LSTM's (h, c) of B episodes, one column each; reset(j) at episode j's start.
template <typename S>
struct BatchState {
  Mat<S> h, c;
  int batch() const { return int(h.cols()); }
  void reset() {
    h.setZero();
    c.setZero();
  }
  void reset(int j) {
    h.col(j).setZero();
    c.col(j).setZero();
  }
};

// One step of B episodes; arrays hold B entries (observations B x C x H x W, adjacent).
template <typename S>
struct BatchInput {
  const S* observation = nullptr;
  const S* tracker_observation = nullptr;   // tracker-aware only
  const int32_t* tracker_action = nullptr;  // tracker-aware only
  // Optional: where set, episode j starts at this step: its state is zeroed first and BPTT
  // stops there (nothing flows back into the episode before).
  const uint8_t* episode_start = nullptr;
};

// Views into the Rollout's buffers (B columns of this step); valid until the slot is
// overwritten.
template <typename S>
struct BatchOutput {
  const S* logits = nullptr;  // num_actions x B, column-major
  const S* values = nullptr;  // B
  const S* trp = nullptr;     // B; null without a TRP head
};

// Views into the Rollout's buffers; valid until that step's slot is overwritten.
template <typename S>
struct StepOutput {
  const S* logits = nullptr;  // num_actions values
  S value = 0;
  S trp = 0;  // 0 if the net has no TRP head
};

template <typename S>
class Network;

// One row of nn_bench's per-layer table: a layer (or the heads together) and the products
// of its forward at one acting step and of its backward over a rollout.
struct LayerCost {
  std::string name;
  std::vector<GemmShape> forward, backward;
};

// Thread CPU seconds spent per layer (indexed as Network::layer_costs()), summed over the
// calls while a Rollout records into it; for nn_bench, null in training.
struct LayerTimes {
  std::vector<double> forward, backward;
};

// Per-worker activations of up to capacity() steps of batch() episodes, kept for backward.
// Allocated once by Network::make_rollout; clear() starts a new rollout without freeing
// anything. Per-step outputs are laid out column t * batch() + j for episode j at step t.
template <typename S>
class Rollout {
 public:
  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int batch() const { return batch_; }
  void clear() { size_ = 0; }
  // Times every layer's forward and backward into *times (resized here) until reset to
  // null. Costs a clock read per layer call.
  void set_profile(LayerTimes* times);
  // Outputs of the recorded steps: logits num_actions x (size() batch()) (column major),
  // values and trp size() batch() each.
  const S* logits() const { return logits_.data(); }
  const S* values() const { return values_.data(); }
  const S* trp() const { return trp_.data(); }
  // Scratch the caller may fill with dL/d(outputs) for backward (same shapes as above).
  S* d_logits() { return d_logits_.data(); }
  S* d_values() { return d_values_.data(); }
  S* d_trp() { return d_trp_.data(); }

 private:
  friend class Network<S>;
  int size_ = 0, capacity_ = 0, batch_ = 1;
  AlignedVec<S> input_;          // HWC observations, n_in per episode and step
  std::vector<uint8_t> starts_;  // per episode and step: its state was reset there
  std::vector<AlignedVec<S>> enc_out_, enc_cache_, body_out_;
  AlignedVec<S> onehot_, embed_, sum_;               // tracker action path
  AlignedVec<S> xh_, cs_, gates_, tanh_c_, h_, dz_;  // LSTM; cs_ has capacity + 1 columns
  AlignedVec<S> logits_, values_, trp_;
  AlignedVec<S> d_logits_, d_values_, d_trp_;
  AlignedVec<S> grad_a_, grad_b_, scratch_;
  LayerTimes* profile_ = nullptr;
  int profile_rows_ = 0;
};

template <typename S>
class Network {
 public:
  // Throws advat::Error if the spec does not fit the input (empty conv output, conv after
  // fc, action counts out of range), naming the spec entry.
  Network(const NetSpec& spec, const NetIo& io);

  const ParamLayout& layout() const { return layout_; }
  size_t num_params() const { return layout_.size(); }
  // Glorot-uniform weights and zero biases into params (num_params() scalars).
  void init_params(S* params, Rng& rng) const { layout_.init(params, rng); }

  const NetIo& io() const { return io_; }
  int num_actions() const { return io_.num_actions; }
  bool tracker_aware() const { return tracker_aware_; }
  bool has_trp() const { return trp_ != nullptr; }
  bool has_lstm() const { return lstm_ != nullptr; }
  int feature_size() const { return feature_size_; }  // encoder output per observation
  int lstm_input_size() const;
  // One line per layer: name, kind, input -> output shape, parameter count.
  std::string summary() const;
  // Encoder layers, body layers, tracker_action.fc, lstm, then "heads" (policy, value,
  // trp together), with the products of one step forward and of backward over T steps.
  // batch: episodes per step.
  std::vector<LayerCost> layer_costs(int T, int batch = 1) const;

  LstmState<S> make_state() const;                  // zeros
  BatchState<S> make_batch_state(int batch) const;  // zeros
  // batch: episodes per step (step() needs 1, step_batch() the state's batch).
  Rollout<S> make_rollout(int max_steps, int batch = 1) const;

  // Acts for one step and records it in ro (slot ro.size(), then ro.size() grows by one);
  // advances state. Throws std::length_error if ro is full. No allocation.
  StepOutput<S> step(const S* params, const StepInput<S>& in, LstmState<S>& state,
                     Rollout<S>& ro) const;
  // Evaluation: same outputs, but records nothing for backward; uses (and clears) scratch,
  // which may be a Rollout of capacity 1.
  StepOutput<S> infer(const S* params, const StepInput<S>& in, LstmState<S>& state,
                      Rollout<S>& scratch) const;

  // Acts for B = ro.batch() episodes, one matrix product per layer, and records the step;
  // advances state (B columns). With B = 1 it gives step()'s bits. Throws
  // std::length_error if ro is full, std::invalid_argument on a batch mismatch.
  BatchOutput<S> step_batch(const S* params, const BatchInput<S>& in, BatchState<S>& state,
                            Rollout<S>& ro) const;
  // Evaluation of B episodes: records nothing for backward; scratch is a Rollout of the
  // state's batch (capacity 1 is enough) and is cleared.
  BatchOutput<S> infer_batch(const S* params, const BatchInput<S>& in, BatchState<S>& state,
                             Rollout<S>& scratch) const;
  // infer_batch() of `batch` episodes whose LSTM state h, c (H x batch, column-major; null
  // without an LSTM) the caller keeps, on a scratch made for at least `batch` episodes: for a
  // sub-batch whose size changes from step to step (a2c's opponent-pool seats) without a
  // Rollout per size. Throws std::invalid_argument if scratch is too small.
  BatchOutput<S> infer_sub_batch(const S* params, const BatchInput<S>& in, int batch, S* h, S* c,
                                 Rollout<S>& scratch) const;

  // BPTT over the ro.size() recorded steps of ro.batch() episodes, the state before the
  // first step (and at every recorded episode start) a constant. d_logits: num_actions x
  // (size() batch()) column-major, d_values, d_trp: size() batch() (d_trp may be null
  // without a TRP head). ADDS dL/dparams into grads (num_params() scalars).
  void backward(const S* params, Rollout<S>& ro, const S* d_logits, const S* d_values,
                const S* d_trp, S* grads) const;

 private:
  // Step t of ro.batch() episodes; h, c: the LSTM state, H x batch (null without LSTM).
  // record: keep what backward needs (step), not only what forward uses (infer).
  BatchOutput<S> forward_at(const S* params, const BatchInput<S>& in, S* h, S* c, Rollout<S>& ro,
                            int t, bool record) const;
  StepOutput<S> forward_one(const S* params, const StepInput<S>& in, LstmState<S>& state,
                            Rollout<S>& ro, int t, bool record) const;
  void copy_observation(const S* chw, S* hwc) const;
  const S* lstm_input(const Rollout<S>& ro) const;  // column 0 of what feeds the LSTM

  NetIo io_;
  bool tracker_aware_ = false;
  int n_in_ = 1;                          // observations per step through the encoder
  int feature_size_ = 0, body_size_ = 0;  // per observation / after body
  int per_step_max_ = 0, scratch_size_ = 0;
  ParamLayout layout_;
  std::vector<std::unique_ptr<Layer<S>>> encoder_, body_;
  std::unique_ptr<Linear<S>> embed_;  // tracker action one-hot -> body_size_
  std::unique_ptr<LstmCell<S>> lstm_;
  std::unique_ptr<Linear<S>> policy_, value_, trp_;
};

}  // namespace advat::a3c::nn
