// Adam (Kingma and Ba) over the weights of one or more MLPs, with bias correction.
#pragma once
#include <cmath>
#include <vector>

#include "engine/learn/mlp.h"

namespace semdp::learn {

template <typename T>
class Adam {
 public:
  explicit Adam(Mlp<T>* net, double lr = 3e-4, double beta1 = 0.9, double beta2 = 0.999,
                double eps = 1e-8)
      : net_(net), lr_(lr), b1_(beta1), b2_(beta2), eps_(eps) {
    for (const Linear<T>& l : net->layers()) {
      mW_.push_back(Mat<T>::Zero(l.W.rows(), l.W.cols()));
      vW_.push_back(Mat<T>::Zero(l.W.rows(), l.W.cols()));
      mb_.push_back(Vec<T>::Zero(l.b.size()));
      vb_.push_back(Vec<T>::Zero(l.b.size()));
    }
  }

  // One step with the gradients in the network's dW, db.
  void Step() {
    ++t_;
    const T c1 = static_cast<T>(1.0 / (1.0 - std::pow(b1_, t_)));
    const T c2 = static_cast<T>(1.0 / (1.0 - std::pow(b2_, t_)));
    const T b1 = static_cast<T>(b1_), b2 = static_cast<T>(b2_);
    const T lr = static_cast<T>(lr_), eps = static_cast<T>(eps_);
    auto& layers = net_->layers();
    for (size_t i = 0; i < layers.size(); ++i) {
      Linear<T>& l = layers[i];
      mW_[i] = b1 * mW_[i] + (T(1) - b1) * l.dW;
      vW_[i] = b2 * vW_[i] + (T(1) - b2) * l.dW.cwiseProduct(l.dW);
      l.W.array() -= lr * (mW_[i].array() * c1) / ((vW_[i].array() * c2).sqrt() + eps);
      mb_[i] = b1 * mb_[i] + (T(1) - b1) * l.db;
      vb_[i] = b2 * vb_[i] + (T(1) - b2) * l.db.cwiseProduct(l.db);
      l.b.array() -= lr * (mb_[i].array() * c1) / ((vb_[i].array() * c2).sqrt() + eps);
    }
  }
  long long steps() const { return t_; }

  // State for checkpoints.
  std::vector<Mat<T>>& mW() { return mW_; }
  std::vector<Mat<T>>& vW() { return vW_; }
  std::vector<Vec<T>>& mb() { return mb_; }
  std::vector<Vec<T>>& vb() { return vb_; }
  long long& step_counter() { return t_; }

 private:
  Mlp<T>* net_;
  double lr_, b1_, b2_, eps_;
  long long t_ = 0;
  std::vector<Mat<T>> mW_, vW_;
  std::vector<Vec<T>> mb_, vb_;
};

// Adam for one scalar (the log temperature).
class ScalarAdam {
 public:
  explicit ScalarAdam(double lr = 3e-4) : lr_(lr) {}
  double Step(double value, double grad) {
    ++t_;
    m_ = 0.9 * m_ + 0.1 * grad;
    v_ = 0.999 * v_ + 0.001 * grad * grad;
    const double mh = m_ / (1 - std::pow(0.9, t_)), vh = v_ / (1 - std::pow(0.999, t_));
    return value - lr_ * mh / (std::sqrt(vh) + 1e-8);
  }
  double m_ = 0, v_ = 0;
  long long t_ = 0;

 private:
  double lr_;
};

}  // namespace semdp::learn
