// A fixed-capacity replay buffer of (obs, action, reward, next obs, done) transitions; the
// oldest are overwritten. Sampling is uniform with the caller's Rng (deterministic).
//
// Save/Load keep it beside a training checkpoint so that a resumed run continues exactly:
//   "SEMDPRPLY\n" (10 bytes), uint32 version, int32 obs_dim, act_dim, capacity, size,
//   next_index, int64 tag (the trainer's env step), then the first `size` columns of obs,
//   next obs, action (float32, column-major), reward, done, and a uint64 FNV-1a hash of all
//   before it. About (2 obs_dim + act_dim + 2) * 4 bytes per transition: 0.62 GB for 1e6
//   PointPush1 transitions.
#pragma once
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "engine/learn/mlp.h"

namespace semdp::learn {

struct Batch {
  Mat<float> obs, action, next_obs;  // columns are transitions
  Vec<float> reward, done;
};

class ReplayBuffer {
 public:
  ReplayBuffer(int obs_dim, int act_dim, int capacity)
      : obs_dim_(obs_dim),
        act_dim_(act_dim),
        capacity_(capacity),
        obs_(obs_dim, capacity),
        next_(obs_dim, capacity),
        act_(act_dim, capacity),
        rew_(capacity),
        done_(capacity) {
    if (capacity < 1) ThrowBadInput("the replay buffer needs a positive capacity");
  }

  void Add(const std::vector<double>& obs, const std::vector<double>& action, double reward,
           const std::vector<double>& next_obs, bool done) {
    if (static_cast<int>(obs.size()) != obs_dim_ || static_cast<int>(next_obs.size()) != obs_dim_ ||
        static_cast<int>(action.size()) != act_dim_)
      ThrowBadInput("replay transition has the wrong size");
    for (int i = 0; i < obs_dim_; ++i) {
      obs_(i, next_index_) = static_cast<float>(obs[i]);
      next_(i, next_index_) = static_cast<float>(next_obs[i]);
    }
    for (int i = 0; i < act_dim_; ++i) act_(i, next_index_) = static_cast<float>(action[i]);
    rew_(next_index_) = static_cast<float>(reward);
    done_(next_index_) = done ? 1.0f : 0.0f;
    next_index_ = (next_index_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
  }

  int size() const { return size_; }
  // Transition i in storage order (0 .. size-1; the oldest first until the buffer wraps).
  bool terminal(int i) const { return done_(i) != 0.0f; }
  float reward(int i) const { return rew_(i); }
  int capacity() const { return capacity_; }

  // Writes the buffer atomically with `tag` (the trainer's env step). Throws on I/O failure.
  void Save(const std::string& path, long long tag) const;
  // Replaces the contents with the file's and returns its tag. Throws semdp::Error (bad input)
  // for a missing, truncated, corrupt or non-finite file, or one whose observation size, action
  // size or capacity differ from this buffer's.
  long long Load(const std::string& path);

  Batch Sample(int batch, Rng* rng) const {
    if (size_ == 0) ThrowRuntime("sampling from an empty replay buffer");
    Batch b;
    b.obs.resize(obs_dim_, batch);
    b.next_obs.resize(obs_dim_, batch);
    b.action.resize(act_dim_, batch);
    b.reward.resize(batch);
    b.done.resize(batch);
    for (int k = 0; k < batch; ++k) {
      const int i = static_cast<int>(rng->Below(static_cast<uint64_t>(size_)));
      b.obs.col(k) = obs_.col(i);
      b.next_obs.col(k) = next_.col(i);
      b.action.col(k) = act_.col(i);
      b.reward(k) = rew_(i);
      b.done(k) = done_(i);
    }
    return b;
  }

 private:
  int obs_dim_, act_dim_, capacity_;
  Mat<float> obs_, next_, act_;
  Vec<float> rew_, done_;
  int next_index_ = 0, size_ = 0;
};

}  // namespace semdp::learn
