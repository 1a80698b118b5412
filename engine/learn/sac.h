// Soft Actor-Critic (Haarnoja et al. 2018) with twin critics, target networks, automatic
// temperature and a tanh-squashed Gaussian actor (reference section 4). The losses are free
// functions templated on the scalar so the gradient checks run them in double; SacAgent runs
// them in float.
//
// Sections: config | networks | losses (critic, actor, temperature) | SacAgent.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "engine/core/pair_runner.h"
#include "engine/core/rng.h"
#include "engine/learn/adam.h"
#include "engine/learn/mlp.h"
#include "engine/learn/replay_buffer.h"
#include "engine/learn/squashed_gaussian.h"

namespace semdp::learn {

// ---- config: the reference's hyperparameters as defaults ----
struct SacConfig {
  int obs_dim = 0, act_dim = 0;
  int hidden = 256;
  double gamma = 0.99, tau = 0.005, lr = 3e-4;
  double initial_alpha = 0.2;
  double target_entropy = 0;  // 0: use -act_dim
  int batch = 256;
  int replay_capacity = 1000000;
  int random_steps = 10000;  // uniform actions before the policy acts
  double TargetEntropy() const { return target_entropy != 0 ? target_entropy : -act_dim; }
};

// ---- networks ----
template <typename T>
struct SacNets {
  Mlp<T> actor, q1, q2, q1_target, q2_target;
  SacNets() = default;
  SacNets(const SacConfig& c, Rng* rng)
      : actor({c.obs_dim, c.hidden, c.hidden, 2 * c.act_dim}, rng),
        q1({c.obs_dim + c.act_dim, c.hidden, c.hidden, 1}, rng),
        q2({c.obs_dim + c.act_dim, c.hidden, c.hidden, 1}, rng),
        q1_target(q1),
        q2_target(q2) {}
};

template <typename T>
Mat<T> Stack(const Mat<T>& top, const Mat<T>& bottom) {
  Mat<T> m(top.rows() + bottom.rows(), top.cols());
  m << top, bottom;
  return m;
}

// ---- losses ----
// The twin critics' passes are independent; `both(f, g)` runs two such pieces of work (in order
// here, at once with a PairRunner, which is such a functor). The results do not depend on which:
// each piece touches its own network, and the sums over both are taken afterwards in a fixed order.
struct InOrder {
  template <typename F, typename G>
  void operator()(F&& f, G&& g) const {
    f();
    g();
  }
};

// Critic: y = r + gamma (1 - done) (min_j Q'_j(s', a') - alpha log pi(a'|s')), a' from the actor
// with noise eps_next; loss = mean (Q1 - y)^2 + mean (Q2 - y)^2. Leaves gradients in q1, q2.
template <typename T, typename Both = InOrder>
T CriticLossAndGrad(SacNets<T>* n, const Mat<T>& obs, const Mat<T>& action, const Vec<T>& reward,
                    const Mat<T>& next_obs, const Vec<T>& done, const Mat<T>& eps_next, T alpha,
                    T gamma, Both&& both = Both()) {
  const int batch = static_cast<int>(obs.cols());
  const SquashedSample<T> next = SampleSquashed<T>(n->actor.Predict(next_obs), eps_next);
  const Mat<T> next_in = Stack<T>(next_obs, next.a);
  Mat<T> tq1, tq2;
  both([&] { tq1 = n->q1_target.Predict(next_in); }, [&] { tq2 = n->q2_target.Predict(next_in); });
  Vec<T> y(batch);
  for (int b = 0; b < batch; ++b)
    y(b) = reward(b) +
           gamma * (T(1) - done(b)) * (std::min(tq1(0, b), tq2(0, b)) - alpha * next.log_prob(b));
  const Mat<T> in = Stack<T>(obs, action);
  Vec<T> e1(batch), e2(batch);  // Q_j - y
  auto fit = [&](Mlp<T>* q, Vec<T>* e) {
    const Mat<T>& out = q->Forward(in);
    Mat<T> d(1, batch);
    for (int b = 0; b < batch; ++b) {
      (*e)(b) = out(0, b) - y(b);
      d(0, b) = T(2) * (*e)(b) / batch;
    }
    q->ZeroGrad();
    q->Backward(d, true, false);
  };
  both([&] { fit(&n->q1, &e1); }, [&] { fit(&n->q2, &e2); });
  T loss = 0;
  for (const Vec<T>* e : {&e1, &e2})
    for (int b = 0; b < batch; ++b) loss += (*e)(b) * (*e)(b) / batch;
  return loss;
}

// Actor: loss = mean (alpha log pi(a|s) - min_j Q_j(s, a)), a reparameterised with eps. Leaves
// gradients in the actor; the critics' weight gradients are left alone. Returns the loss;
// `mean_log_prob` receives mean log pi for the temperature.
template <typename T, typename Both = InOrder>
T ActorLossAndGrad(SacNets<T>* n, const Mat<T>& obs, const Mat<T>& eps, T alpha, T* mean_log_prob,
                   Both&& both = Both()) {
  const int batch = static_cast<int>(obs.cols()), act = static_cast<int>(eps.rows());
  const Mat<T> head = n->actor.Forward(obs);
  const SquashedSample<T> s = SampleSquashed<T>(head, eps);
  const Mat<T> in = Stack<T>(obs, s.a);
  Mat<T> o1, o2;
  both([&] { o1 = n->q1.Forward(in); }, [&] { o2 = n->q2.Forward(in); });
  Mat<T> d1 = Mat<T>::Zero(1, batch), d2 = Mat<T>::Zero(1, batch);
  T loss = 0, lp = 0;
  for (int b = 0; b < batch; ++b) {
    const bool first = o1(0, b) <= o2(0, b);
    loss += (alpha * s.log_prob(b) - (first ? o1(0, b) : o2(0, b))) / batch;
    lp += s.log_prob(b) / batch;
    (first ? d1 : d2)(0, b) = T(-1) / batch;
  }
  // Only the action gradient is needed from the critics here, not their weight gradients.
  Mat<T> g1, g2;
  both([&] { g1 = n->q1.Backward(d1, false, true); },
       [&] { g2 = n->q2.Backward(d2, false, true); });
  const Mat<T> g_a = g1.bottomRows(act) + g2.bottomRows(act);
  const Vec<T> w = Vec<T>::Constant(batch, alpha / batch);
  n->actor.ZeroGrad();
  n->actor.Backward(SquashedBackward<T>(s, w, g_a), true, false);
  if (mean_log_prob != nullptr) *mean_log_prob = lp;
  return loss;
}

// ---- SacAgent ----
struct SacStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, entropy = 0;
};

class SacAgent {
 public:
  // threads 2: the twin critics' passes, optimiser steps and target updates run at once on two
  // cores (PairRunner); the results are the same bit for bit as with 1.
  SacAgent(const SacConfig& config, uint64_t seed, int threads = 1);

  // Mean action (deterministic) or a sample; obs of size obs_dim. Throws for NaN input.
  std::vector<double> Act(const std::vector<double>& obs, bool deterministic);
  SacStats Update(const Batch& batch);

  const SacConfig& config() const { return config_; }
  double alpha() const { return std::exp(log_alpha_); }
  long long updates() const { return updates_; }
  int threads() const { return pair_->parallel() ? 2 : 1; }
  SacNets<float>& nets() { return nets_; }
  Rng& rng() { return rng_; }

  // Everything a checkpoint holds, in a fixed order (weights, optimiser moments, temperature).
  std::vector<Mat<float>*> StateMatrices();
  std::vector<Vec<float>*> StateVectors();
  std::vector<double*> StateScalars();
  std::vector<long long*> StateCounters();
  // The actor alone (weights, then biases): what acting needs, what a shipped policy holds.
  std::vector<Mat<float>*> ActorMatrices();
  std::vector<Vec<float>*> ActorVectors();

 private:
  Mat<float> Noise(int rows, int cols);

  SacConfig config_;
  Rng rng_;
  SacNets<float> nets_;
  Adam<float> actor_opt_, q1_opt_, q2_opt_;
  double log_alpha_;
  ScalarAdam alpha_opt_;
  long long updates_ = 0;
  std::unique_ptr<PairRunner> pair_;
};

}  // namespace semdp::learn
