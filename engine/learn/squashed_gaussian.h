// The tanh-squashed Gaussian policy head: the actor MLP outputs (mean, log std) per action
// dimension; a = tanh(mean + std * eps) with eps ~ N(0, 1) (reparameterised). Log std is
// clamped to [-20, 2]; log pi includes the tanh change of variables in its stable form
// log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)).
#pragma once
#include <algorithm>
#include <cmath>

#include "engine/learn/mlp.h"

namespace semdp::learn {

constexpr double kLogStdMin = -20.0, kLogStdMax = 2.0;

template <typename T>
struct SquashedSample {
  Mat<T> u, a, eps, log_std;  // act x B (log_std after the clamp)
  Mat<T> clamped;             // 1 where the clamp was active (no gradient)
  Vec<T> log_prob;            // B
};

template <typename T>
T Softplus(T x) {
  return x > T(20) ? x : std::log1p(std::exp(x));
}

// head: (2 act) x B, rows [0, act) the mean, [act, 2 act) the raw log std; eps: act x B.
template <typename T>
SquashedSample<T> SampleSquashed(const Mat<T>& head, const Mat<T>& eps) {
  const int act = static_cast<int>(head.rows() / 2), batch = static_cast<int>(head.cols());
  SquashedSample<T> s;
  s.eps = eps;
  s.u.resize(act, batch);
  s.a.resize(act, batch);
  s.log_std.resize(act, batch);
  s.clamped.resize(act, batch);
  s.log_prob = Vec<T>::Zero(batch);
  const T half_log_2pi = static_cast<T>(0.5 * std::log(2 * M_PI));
  for (int b = 0; b < batch; ++b)
    for (int i = 0; i < act; ++i) {
      const T raw = head(act + i, b);
      const T ls = std::clamp(raw, T(kLogStdMin), T(kLogStdMax));
      s.clamped(i, b) = (raw < T(kLogStdMin) || raw > T(kLogStdMax)) ? T(1) : T(0);
      s.log_std(i, b) = ls;
      const T u = head(i, b) + std::exp(ls) * eps(i, b);
      s.u(i, b) = u;
      s.a(i, b) = std::tanh(u);
      const T log_1m_tanh2 = T(2) * (T(std::log(2.0)) - u - Softplus(T(-2) * u));
      s.log_prob(b) += T(-0.5) * eps(i, b) * eps(i, b) - ls - half_log_2pi - log_1m_tanh2;
    }
  return s;
}

// Gradient with respect to the head of L = sum_b (w_lp(b) log pi_b + sum_i g_a(i, b) a_ib),
// eps held fixed: d/du = w_lp 2 tanh(u) + g_a (1 - a^2); d/dmean = d/du;
// d/dlogstd = -w_lp + d/du * std * eps (zero where the clamp was active).
template <typename T>
Mat<T> SquashedBackward(const SquashedSample<T>& s, const Vec<T>& w_logprob, const Mat<T>& g_a) {
  const int act = static_cast<int>(s.u.rows()), batch = static_cast<int>(s.u.cols());
  Mat<T> d(2 * act, batch);
  for (int b = 0; b < batch; ++b)
    for (int i = 0; i < act; ++i) {
      const T a = s.a(i, b);
      const T du = w_logprob(b) * T(2) * a + g_a(i, b) * (T(1) - a * a);
      d(i, b) = du;
      const T dls = -w_logprob(b) + du * std::exp(s.log_std(i, b)) * s.eps(i, b);
      d(act + i, b) = s.clamped(i, b) > T(0) ? T(0) : dls;
    }
  return d;
}

// The mean action tanh(mean) (evaluation).
template <typename T>
Mat<T> MeanAction(const Mat<T>& head) {
  const int act = static_cast<int>(head.rows() / 2);
  return head.topRows(act).array().tanh().matrix();
}

}  // namespace semdp::learn
