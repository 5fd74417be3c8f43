#pragma once
// Description
//     Scalar and vector types used throughout libsph. The particle state is stored in double
//     precision (Real); physics written for a spatial dimension D uses Vec<D>.

#include <Eigen/Core>
#include <cstddef>

namespace sph {

using Real = double;
using Label = std::ptrdiff_t;

template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

}  // namespace sph
