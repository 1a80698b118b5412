// C = alpha op(A) op(B) + beta C for the MLPs. Float goes to OpenBLAS (runtime CPU dispatch,
// 2-3x Eigen's own kernels here: see `semdp bench sac`); double, used by the gradient checks,
// stays in Eigen. The rest of the engine's Eigen code is untouched.
#pragma once
#include <cblas.h>

#include <string>

#include "engine/learn/mlp_types.h"

namespace semdp::learn {

// The kernel set OpenBLAS chose for this CPU at load time (OPENBLAS_CORETYPE overrides it) and
// its thread count. Float results depend on both, so runs record them.
inline std::string BlasKernels() {
  return openblas_get_corename();
}
inline int BlasThreads() {
  return openblas_get_num_threads();
}
inline std::string BlasSummary() {
  const int n = BlasThreads();
  return "OpenBLAS " + BlasKernels() + " kernels, " + std::to_string(n) +
         (n == 1 ? " thread" : " threads");
}

template <typename T>
void EigenGemm(const Mat<T>& A, bool ta, const Mat<T>& B, bool tb, T alpha, T beta, Mat<T>* C) {
  Mat<T> p;
  if (ta && tb)
    p.noalias() = A.transpose() * B.transpose();
  else if (ta)
    p.noalias() = A.transpose() * B;
  else if (tb)
    p.noalias() = A * B.transpose();
  else
    p.noalias() = A * B;
  if (beta == T(0))
    *C = alpha * p;
  else
    *C = alpha * p + beta * *C;
}

inline void Gemm(const Mat<float>& A, bool ta, const Mat<float>& B, bool tb, float alpha,
                 float beta, Mat<float>* C) {
  const int m = static_cast<int>(ta ? A.cols() : A.rows());
  const int k = static_cast<int>(ta ? A.rows() : A.cols());
  const int n = static_cast<int>(tb ? B.rows() : B.cols());
  if (beta == 0.0f) C->resize(m, n);
  cblas_sgemm(CblasColMajor, ta ? CblasTrans : CblasNoTrans, tb ? CblasTrans : CblasNoTrans, m, n,
              k, alpha, A.data(), static_cast<int>(A.rows()), B.data(), static_cast<int>(B.rows()),
              beta, C->data(), m);
}

// y = A x for one column x, each entry summed over k = 0, 1, ... in turn (the SIMD lanes run
// across the entries, never across k), so the result is the same on every CPU and kernel set.
template <typename T>
void FixedOrderMatVec(const Mat<T>& A, const Mat<T>& x, Mat<T>* y) {
  y->setZero(A.rows(), 1);
  for (Eigen::Index k = 0; k < A.cols(); ++k) y->col(0) += A.col(k) * x(k, 0);
}

inline void Gemm(const Mat<double>& A, bool ta, const Mat<double>& B, bool tb, double alpha,
                 double beta, Mat<double>* C) {
  EigenGemm(A, ta, B, tb, alpha, beta, C);
}

}  // namespace semdp::learn
