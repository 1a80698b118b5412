#include "engine/learn/sac.h"

#include <cmath>

#include "engine/core/error.h"

namespace semdp::learn {

SacAgent::SacAgent(const SacConfig& c, uint64_t seed, int threads)
    : config_(c),
      rng_(seed),
      nets_(c, &rng_),
      actor_opt_(&nets_.actor, c.lr),
      q1_opt_(&nets_.q1, c.lr),
      q2_opt_(&nets_.q2, c.lr),
      log_alpha_(std::log(c.initial_alpha)),
      alpha_opt_(c.lr) {
  if (threads != 1 && threads != 2) ThrowBadInput("SAC runs on 1 or 2 threads");
  pair_ = std::make_unique<PairRunner>(threads == 2);
  if (c.obs_dim < 1 || c.act_dim < 1 || c.hidden < 1 || c.batch < 1)
    ThrowBadInput("SAC needs positive observation, action, hidden and batch sizes");
  if (!(c.initial_alpha > 0)) ThrowBadInput("SAC's initial temperature must be positive");
}

Mat<float> SacAgent::Noise(int rows, int cols) {
  Mat<float> m(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m(r, c) = static_cast<float>(rng_.Normal());
  return m;
}

std::vector<double> SacAgent::Act(const std::vector<double>& obs, bool deterministic) {
  if (static_cast<int>(obs.size()) != config_.obs_dim)
    ThrowBadInput("the policy takes " + std::to_string(config_.obs_dim) + " inputs, got " +
                  std::to_string(obs.size()));
  Mat<float> x(config_.obs_dim, 1);
  for (int i = 0; i < config_.obs_dim; ++i) {
    if (!std::isfinite(obs[i]))
      ThrowBadInput("observation entry " + std::to_string(i) + " is not finite");
    x(i, 0) = static_cast<float>(obs[i]);
  }
  const Mat<float> head = nets_.actor.Predict(x);
  const Mat<float> a = deterministic ? MeanAction<float>(head)
                                     : SampleSquashed<float>(head, Noise(config_.act_dim, 1)).a;
  std::vector<double> out(config_.act_dim);
  for (int i = 0; i < config_.act_dim; ++i) out[i] = a(i, 0);
  return out;
}

SacStats SacAgent::Update(const Batch& b) {
  const int batch = static_cast<int>(b.obs.cols());
  const float alpha = static_cast<float>(std::exp(log_alpha_));
  PairRunner& both = *pair_;  // both(f, g): the twin critics' pieces, at once with 2 threads
  SacStats st;
  st.critic_loss = CriticLossAndGrad<float>(&nets_, b.obs, b.action, b.reward, b.next_obs, b.done,
                                            Noise(config_.act_dim, batch), alpha,
                                            static_cast<float>(config_.gamma), both);
  both([this] { q1_opt_.Step(); }, [this] { q2_opt_.Step(); });
  float mean_log_prob = 0;
  st.actor_loss = ActorLossAndGrad<float>(&nets_, b.obs, Noise(config_.act_dim, batch), alpha,
                                          &mean_log_prob, both);
  actor_opt_.Step();
  // Temperature: L = -log_alpha (log pi + target entropy), so dL/dlog_alpha = -(E log pi + H).
  log_alpha_ = alpha_opt_.Step(log_alpha_, -(mean_log_prob + config_.TargetEntropy()));
  const float tau = static_cast<float>(config_.tau);
  both([&] { nets_.q1_target.Polyak(nets_.q1, tau); },
       [&] { nets_.q2_target.Polyak(nets_.q2, tau); });
  ++updates_;
  st.alpha = std::exp(log_alpha_);
  st.entropy = -mean_log_prob;
  return st;
}

std::vector<Mat<float>*> SacAgent::StateMatrices() {
  std::vector<Mat<float>*> v;
  for (Mlp<float>* n : {&nets_.actor, &nets_.q1, &nets_.q2, &nets_.q1_target, &nets_.q2_target})
    for (Linear<float>& l : n->layers()) v.push_back(&l.W);
  for (Adam<float>* o : {&actor_opt_, &q1_opt_, &q2_opt_}) {
    for (Mat<float>& m : o->mW()) v.push_back(&m);
    for (Mat<float>& m : o->vW()) v.push_back(&m);
  }
  return v;
}

std::vector<Vec<float>*> SacAgent::StateVectors() {
  std::vector<Vec<float>*> v;
  for (Mlp<float>* n : {&nets_.actor, &nets_.q1, &nets_.q2, &nets_.q1_target, &nets_.q2_target})
    for (Linear<float>& l : n->layers()) v.push_back(&l.b);
  for (Adam<float>* o : {&actor_opt_, &q1_opt_, &q2_opt_}) {
    for (Vec<float>& m : o->mb()) v.push_back(&m);
    for (Vec<float>& m : o->vb()) v.push_back(&m);
  }
  return v;
}

std::vector<double*> SacAgent::StateScalars() {
  return {&log_alpha_, &alpha_opt_.m_, &alpha_opt_.v_};
}

std::vector<long long*> SacAgent::StateCounters() {
  std::vector<long long*> v = {&updates_, &alpha_opt_.t_, &actor_opt_.step_counter(),
                               &q1_opt_.step_counter(), &q2_opt_.step_counter()};
  // The noise generator, so a resumed run draws the same noise it would have.
  static_assert(sizeof(long long) == sizeof(uint64_t));
  for (int i = 0; i < 4; ++i) v.push_back(reinterpret_cast<long long*>(rng_.state() + i));
  return v;
}

std::vector<Mat<float>*> SacAgent::ActorMatrices() {
  std::vector<Mat<float>*> v;
  for (Linear<float>& l : nets_.actor.layers()) v.push_back(&l.W);
  return v;
}

std::vector<Vec<float>*> SacAgent::ActorVectors() {
  std::vector<Vec<float>*> v;
  for (Linear<float>& l : nets_.actor.layers()) v.push_back(&l.b);
  return v;
}

}  // namespace semdp::learn
