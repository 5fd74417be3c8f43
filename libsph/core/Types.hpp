#pragma once
// Description
//     Scalar and vector types used throughout libsph. The particle state is stored in double
//     precision (Real) unless the build asks for single (CMake SPH_PRECISION=single, which
//     defines SPH_SINGLE_PRECISION; etc/doc/performance.md, "Precision"): the simulated time, the ODE states
//     and the files stay double either way. Physics written for a spatial dimension D uses Vec<D>.

#include <Eigen/Core>
#include <cstddef>

namespace sph {

#ifdef SPH_SINGLE_PRECISION
using Real = float;
#else
using Real = double;
#endif
using Label = std::ptrdiff_t;

template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

}  // namespace sph
