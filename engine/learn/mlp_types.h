// Matrix types of the learning code (columns are batch entries).
#pragma once
#include <Eigen/Dense>

namespace semdp::learn {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <typename T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

}  // namespace semdp::learn
