// SAC: gradient checks of every layer and loss against central finite differences (in double),
// the squashed Gaussian's log-density against direct numerical integration, Adam against a
// hand-computed step, the replay buffer, and a small learning problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/error.h"
#include "engine/learn/adam.h"
#include "engine/learn/mlp.h"
#include "engine/learn/replay_buffer.h"
#include "engine/learn/sac.h"
#include "engine/learn/squashed_gaussian.h"

namespace semdp::learn {
namespace {

using MatD = Mat<double>;
using VecD = Vec<double>;

MatD RandomMat(int r, int c, Rng* rng, double scale = 1.0) {
  MatD m(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) m(i, j) = scale * rng->Uniform(-1, 1);
  return m;
}

// Checks every weight and bias of `net` against finite differences of loss().
template <typename LossFn>
void CheckWeights(Mlp<double>* net, LossFn loss, const char* what) {
  const double h = 1e-6;
  for (size_t li = 0; li < net->layers().size(); ++li) {
    Linear<double>& l = net->layers()[li];
    const MatD dW = l.dW;
    const VecD db = l.db;
    for (int c = 0; c < l.W.cols(); c += 3)
      for (int r = 0; r < l.W.rows(); r += 2) {
        const double w = l.W(r, c);
        l.W(r, c) = w + h;
        const double lp = loss();
        l.W(r, c) = w - h;
        const double lm = loss();
        l.W(r, c) = w;
        EXPECT_NEAR((lp - lm) / (2 * h), dW(r, c), 1e-5 * (1 + std::fabs(dW(r, c))))
            << what << " layer " << li << " W(" << r << "," << c << ")";
      }
    for (int r = 0; r < l.b.size(); ++r) {
      const double v = l.b(r);
      l.b(r) = v + h;
      const double lp = loss();
      l.b(r) = v - h;
      const double lm = loss();
      l.b(r) = v;
      EXPECT_NEAR((lp - lm) / (2 * h), db(r), 1e-5 * (1 + std::fabs(db(r))))
          << what << " layer " << li << " b(" << r << ")";
    }
  }
}

TEST(Mlp, BackwardMatchesFiniteDifferences) {
  Rng rng(1);
  Mlp<double> net({5, 7, 6, 3}, &rng);
  const MatD x = RandomMat(5, 4, &rng), target = RandomMat(3, 4, &rng);
  auto loss = [&]() { return 0.5 * (net.Predict(x) - target).squaredNorm(); };
  net.ZeroGrad();
  const MatD y = net.Forward(x);
  const MatD dx = net.Backward(y - target);
  CheckWeights(&net, loss, "mlp");
  // Input gradient too (the critic's action gradient comes from here).
  const double h = 1e-6;
  MatD xp = x;
  for (int c = 0; c < x.cols(); ++c)
    for (int r = 0; r < x.rows(); ++r) {
      xp(r, c) = x(r, c) + h;
      const double lp = 0.5 * (net.Predict(xp) - target).squaredNorm();
      xp(r, c) = x(r, c) - h;
      const double lm = 0.5 * (net.Predict(xp) - target).squaredNorm();
      xp(r, c) = x(r, c);
      EXPECT_NEAR((lp - lm) / (2 * h), dx(r, c), 1e-6) << r << "," << c;
    }
}

// Acting (one column) must not depend on OpenBLAS's kernel set: the product is summed in a
// fixed order. Reference: scalar loops in that order (bit for bit), and the BLAS batch path
// (to rounding).
TEST(Mlp, OneColumnPredictIsAFixedOrderProduct) {
  Rng rng(3);
  Mlp<float> net({37, 64, 64, 4}, &rng);
  for (Linear<float>& l : net.layers())
    for (int i = 0; i < l.b.size(); ++i) l.b(i) = static_cast<float>(rng.Uniform(-0.3, 0.3));
  Mat<float> x(37, 2);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.Uniform(-2, 2));
  std::vector<float> h(x.data(), x.data() + 37);
  for (size_t n = 0; n < net.layers().size(); ++n) {
    const Linear<float>& l = net.layers()[n];
    std::vector<float> y(l.W.rows(), 0.0f);
    for (int k = 0; k < l.W.cols(); ++k)
      for (int i = 0; i < l.W.rows(); ++i) y[i] += l.W(i, k) * h[k];
    for (int i = 0; i < l.W.rows(); ++i) {
      y[i] += l.b(i);
      if (n + 1 < net.layers().size()) y[i] = std::max(y[i], 0.0f);
    }
    h = y;
  }
  const Mat<float> one = net.Predict(x.col(0));
  const Mat<float> batch = net.Predict(x);
  ASSERT_EQ(one.rows(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(one(i, 0), h[i]) << i;
    EXPECT_NEAR(batch(i, 0), h[i], 1e-4f * (1 + std::fabs(h[i]))) << i;
  }
}

TEST(Mlp, XavierUniformWeightsAndZeroBiases) {
  Rng rng(2);
  Mlp<double> net({100, 300}, &rng);
  const double limit = std::sqrt(6.0 / 400);
  EXPECT_LE(net.layers()[0].W.cwiseAbs().maxCoeff(), limit);
  EXPECT_GT(net.layers()[0].W.cwiseAbs().maxCoeff(), 0.95 * limit);
  // Variance of U(-l, l) is l^2 / 3 = 2 / (in + out).
  const double var = net.layers()[0].W.squaredNorm() / net.layers()[0].W.size();
  EXPECT_NEAR(var, 2.0 / 400, 0.05 * 2.0 / 400);
  EXPECT_EQ(net.layers()[0].b.squaredNorm(), 0.0);
}

TEST(SquashedGaussian, LogProbIsTheDensityOfTanhOfAGaussian) {
  // 1-D: mean 0.3, log std -0.4. The density of a = tanh(u) is N(u) / (1 - a^2).
  const double mean = 0.3, ls = -0.4, sd = std::exp(ls);
  for (double eps : {-1.7, -0.2, 0.0, 0.9, 2.5}) {
    MatD head(2, 1);
    head << mean, ls;
    MatD e(1, 1);
    e << eps;
    const auto s = SampleSquashed<double>(head, e);
    const double u = mean + sd * eps, a = std::tanh(u);
    const double normal = std::exp(-0.5 * eps * eps) / (sd * std::sqrt(2 * M_PI));
    EXPECT_NEAR(s.a(0, 0), a, 1e-12);
    EXPECT_NEAR(s.log_prob(0), std::log(normal / (1 - a * a)), 1e-9);
  }
  // The density integrates to one over (-1, 1).
  double total = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double a = -1 + (i + 0.5) * 2.0 / n, u = std::atanh(a);
    const double eps = (u - mean) / sd;
    MatD head(2, 1), e(1, 1);
    head << mean, ls;
    e << eps;
    total += std::exp(SampleSquashed<double>(head, e).log_prob(0)) * 2.0 / n;
  }
  EXPECT_NEAR(total, 1.0, 1e-3);
}

TEST(SquashedGaussian, BackwardMatchesFiniteDifferencesAndRespectsTheClamp) {
  Rng rng(3);
  MatD head = RandomMat(4, 5, &rng, 1.5);
  head(3, 4) = 3.0;  // above the clamp: no gradient for it
  const MatD eps = RandomMat(2, 5, &rng, 1.5), ga = RandomMat(2, 5, &rng);
  VecD w(5);
  w << 0.3, -0.5, 1.0, 0.2, 0.7;
  auto loss = [&](const MatD& hd) {
    const auto s = SampleSquashed<double>(hd, eps);
    return w.dot(s.log_prob) + (ga.cwiseProduct(s.a)).sum();
  };
  const MatD d = SquashedBackward<double>(SampleSquashed<double>(head, eps), w, ga);
  const double h = 1e-6;
  for (int c = 0; c < head.cols(); ++c)
    for (int r = 0; r < head.rows(); ++r) {
      MatD p = head, m = head;
      p(r, c) += h;
      m(r, c) -= h;
      EXPECT_NEAR((loss(p) - loss(m)) / (2 * h), d(r, c), 1e-6) << r << "," << c;
    }
  EXPECT_EQ(d(3, 4), 0.0);
}

SacConfig SmallConfig() {
  SacConfig c;
  c.obs_dim = 4;
  c.act_dim = 2;
  c.hidden = 8;
  return c;
}

TEST(SacLosses, CriticGradientsMatchFiniteDifferences) {
  Rng rng(4);
  SacNets<double> n(SmallConfig(), &rng);
  // Targets differ from the online critics, as after some updates.
  n.q1_target.layers()[0].W.array() += 0.1;
  const int B = 6;
  const MatD obs = RandomMat(4, B, &rng), act = RandomMat(2, B, &rng), next = RandomMat(4, B, &rng);
  const MatD eps = RandomMat(2, B, &rng);
  VecD rew = RandomMat(B, 1, &rng), done = VecD::Zero(B);
  done(2) = 1;
  auto loss = [&]() {
    SacNets<double> copy = n;
    return CriticLossAndGrad<double>(&copy, obs, act, rew, next, done, eps, 0.2, 0.99);
  };
  CriticLossAndGrad<double>(&n, obs, act, rew, next, done, eps, 0.2, 0.99);
  CheckWeights(&n.q1, loss, "q1");
  CheckWeights(&n.q2, loss, "q2");
}

TEST(SacLosses, ActorGradientsMatchFiniteDifferences) {
  Rng rng(5);
  SacNets<double> n(SmallConfig(), &rng);
  const int B = 6;
  const MatD obs = RandomMat(4, B, &rng), eps = RandomMat(2, B, &rng);
  auto loss = [&]() {
    SacNets<double> copy = n;
    return ActorLossAndGrad<double>(&copy, obs, eps, 0.3, nullptr);
  };
  ActorLossAndGrad<double>(&n, obs, eps, 0.3, nullptr);
  CheckWeights(&n.actor, loss, "actor");
}

TEST(Adam, FirstStepMovesEachWeightByTheLearningRate) {
  // With bias correction the first step is lr * g / (|g| + eps) = lr * sign(g).
  Rng rng(6);
  Mlp<double> net({2, 2}, &rng);
  const MatD w0 = net.layers()[0].W;
  net.layers()[0].dW << 0.5, -2.0, 1e-3, 0.0;
  net.layers()[0].db << 1.0, -1.0;
  Adam<double> opt(&net, 0.01);
  opt.Step();
  EXPECT_NEAR(net.layers()[0].W(0, 0) - w0(0, 0), -0.01, 1e-8);
  EXPECT_NEAR(net.layers()[0].W(0, 1) - w0(0, 1), 0.01, 1e-8);
  EXPECT_NEAR(net.layers()[0].W(1, 0) - w0(1, 0), -0.01, 1e-7);
  EXPECT_EQ(net.layers()[0].W(1, 1), w0(1, 1));
}

TEST(ReplayBuffer, OverwritesTheOldestAndSamplesStoredTransitions) {
  ReplayBuffer buf(1, 1, 3);
  for (int i = 0; i < 5; ++i) buf.Add({double(i)}, {0.1 * i}, i, {double(i + 1)}, false);
  EXPECT_EQ(buf.size(), 3);
  Rng rng(7);
  const Batch b = buf.Sample(200, &rng);
  for (int k = 0; k < 200; ++k) {
    EXPECT_GE(b.obs(0, k), 2.0f);  // 0 and 1 were overwritten
    EXPECT_EQ(b.next_obs(0, k), b.obs(0, k) + 1);
    EXPECT_EQ(b.reward(k), b.obs(0, k));
  }
  EXPECT_THROW(buf.Add({1, 2}, {0}, 0, {1}, false), Error);
}

// A one-step problem: reward = -(a - 0.5)^2 whatever the observation, gamma 0. SAC must learn
// a mean action near 0.5 (the entropy bonus pulls it only slightly toward 0).
TEST(SacAgent, LearnsABanditAndIsDeterministicForASeed) {
  auto train = [](uint64_t seed, int threads) {
    SacConfig c;
    c.obs_dim = 2;
    c.act_dim = 1;
    c.hidden = 32;
    c.gamma = 0.0;
    c.batch = 64;
    c.lr = 3e-3;
    SacAgent agent(c, seed, threads);
    ReplayBuffer buf(2, 1, 5000);
    Rng rng(seed + 100);
    for (int i = 0; i < 1500; ++i) {
      const std::vector<double> obs = {rng.Uniform(-1, 1), rng.Uniform(-1, 1)};
      const std::vector<double> a = agent.Act(obs, false);
      buf.Add(obs, a, -(a[0] - 0.5) * (a[0] - 0.5), obs, true);
      if (buf.size() >= 64) agent.Update(buf.Sample(64, &agent.rng()));
    }
    std::vector<Mat<float>> weights;  // every matrix and bias vector, with Adam's moments
    for (const Mat<float>* m : agent.StateMatrices()) weights.push_back(*m);
    for (const Vec<float>* v : agent.StateVectors()) weights.push_back(*v);
    return std::make_pair(agent.Act({0.2, -0.3}, true)[0], weights);
  };
  const auto [a, state] = train(1, 1);
  EXPECT_NEAR(a, 0.5, 0.12);
  EXPECT_EQ(train(1, 1).first, a);
  // The twin critics on two threads: the same agent bit for bit (weights and Adam moments).
  const auto [a2, state2] = train(1, 2);
  EXPECT_EQ(a2, a);
  ASSERT_EQ(state2.size(), state.size());
  for (size_t i = 0; i < state.size(); ++i) EXPECT_TRUE(state2[i] == state[i]) << "matrix " << i;
  EXPECT_THROW(SacAgent(SmallConfig(), 0, 3), Error);
  EXPECT_THROW(SacAgent(SmallConfig(), 0).Act({1, 2, std::nan(""), 4}, true), Error);
}

}  // namespace
}  // namespace semdp::learn
