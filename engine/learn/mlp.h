// A multilayer perceptron with hand-written backward passes: Linear layers with ReLU between
// them and a linear output. Batches are columns (features x batch). Templated on the scalar so
// gradient checks run in double while training runs in float.
//
// Sections: Linear | Mlp | Xavier initialisation.
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "engine/core/rng.h"
#include "engine/learn/gemm.h"
#include "engine/learn/mlp_types.h"

namespace semdp::learn {

// ---- Linear: y = W x + b ----
template <typename T>
struct Linear {
  Mat<T> W, dW;  // out x in
  Vec<T> b, db;  // out
  Linear() = default;
  Linear(int in, int out)
      : W(Mat<T>::Zero(out, in)),
        dW(Mat<T>::Zero(out, in)),
        b(Vec<T>::Zero(out)),
        db(Vec<T>::Zero(out)) {}
  int in() const { return static_cast<int>(W.cols()); }
  int out() const { return static_cast<int>(W.rows()); }
};

// ---- Mlp ----
template <typename T>
class Mlp {
 public:
  Mlp() = default;
  // sizes: {in, hidden..., out}. Weights Xavier-uniform from `rng`, biases zero.
  Mlp(const std::vector<int>& sizes, Rng* rng) {
    for (size_t i = 0; i + 1 < sizes.size(); ++i) {
      layers_.emplace_back(sizes[i], sizes[i + 1]);
      const double limit = std::sqrt(6.0 / (sizes[i] + sizes[i + 1]));
      Linear<T>& l = layers_.back();
      for (int c = 0; c < l.W.cols(); ++c)
        for (int r = 0; r < l.W.rows(); ++r)
          l.W(r, c) = static_cast<T>(rng->Uniform(-limit, limit));
    }
  }

  int in() const { return layers_.front().in(); }
  int out() const { return layers_.back().out(); }
  std::vector<Linear<T>>& layers() { return layers_; }
  const std::vector<Linear<T>>& layers() const { return layers_; }

  // Forward for a batch (in x B); keeps what Backward needs.
  const Mat<T>& Forward(const Mat<T>& x) {
    acts_.resize(layers_.size() + 1);
    acts_[0] = x;
    for (size_t i = 0; i < layers_.size(); ++i) {
      const Linear<T>& l = layers_[i];
      Gemm(l.W, false, acts_[i], false, T(1), T(0), &acts_[i + 1]);
      acts_[i + 1].colwise() += l.b;
      if (i + 1 < layers_.size()) acts_[i + 1] = acts_[i + 1].cwiseMax(T(0));
    }
    return acts_.back();
  }

  // Forward without keeping anything (targets, acting). One column (acting) takes a
  // fixed-order product instead of the BLAS: OpenBLAS's kernel sets round differently (the
  // chosen one depends on the CPU and OPENBLAS_CORETYPE), and an episode amplifies the last bit
  // of an action, so a policy would act differently on another machine.
  Mat<T> Predict(const Mat<T>& x) const {
    Mat<T> h = x;
    for (size_t i = 0; i < layers_.size(); ++i) {
      Mat<T> next;
      if (h.cols() == 1)
        FixedOrderMatVec(layers_[i].W, h, &next);
      else
        Gemm(layers_[i].W, false, h, false, T(1), T(0), &next);
      next.colwise() += layers_[i].b;
      if (i + 1 < layers_.size()) next = next.cwiseMax(T(0));
      h = std::move(next);
    }
    return h;
  }

  // Backward from dL/dy (out x B) of the last Forward. With weight_grads it accumulates into
  // dW, db (call ZeroGrad first); with input_grad it returns dL/dx (else an empty matrix).
  // Skipping what a caller does not need saves a fifth of an SAC update.
  Mat<T> Backward(const Mat<T>& dy, bool weight_grads = true, bool input_grad = true) {
    Mat<T> g = dy, gx;
    for (int i = static_cast<int>(layers_.size()) - 1; i >= 0; --i) {
      Linear<T>& l = layers_[i];
      if (i + 1 < static_cast<int>(layers_.size()))  // through the ReLU after layer i
        g = g.cwiseProduct((acts_[i + 1].array() > T(0)).matrix().template cast<T>());
      if (weight_grads) {
        Gemm(g, false, acts_[i], true, T(1), T(1), &l.dW);
        l.db += g.rowwise().sum();
      }
      if (i == 0 && !input_grad) return Mat<T>();
      Gemm(l.W, true, g, false, T(1), T(0), &gx);
      g.swap(gx);
    }
    return g;
  }

  void ZeroGrad() {
    for (Linear<T>& l : layers_) {
      l.dW.setZero();
      l.db.setZero();
    }
  }

  // this = tau * other + (1 - tau) * this (target networks).
  void Polyak(const Mlp& other, T tau) {
    for (size_t i = 0; i < layers_.size(); ++i) {
      layers_[i].W = tau * other.layers_[i].W + (T(1) - tau) * layers_[i].W;
      layers_[i].b = tau * other.layers_[i].b + (T(1) - tau) * layers_[i].b;
    }
  }

  size_t ParameterCount() const {
    size_t n = 0;
    for (const Linear<T>& l : layers_) n += l.W.size() + l.b.size();
    return n;
  }

 private:
  std::vector<Linear<T>> layers_;
  std::vector<Mat<T>> acts_;  // acts_[0] = input, acts_[i+1] = output of layer i (after ReLU)
};

}  // namespace semdp::learn
