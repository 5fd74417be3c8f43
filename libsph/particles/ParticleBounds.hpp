#pragma once
// Description
//     The box a particle set's positions span (of the particles a test keeps); with none,
//     min > max.

#include "geometry/Shape.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace sph {

template <int D, class Keep>
BoundBox<D> positionBounds(const ParticleSet& set, Keep keep) {
    BoundBox<D> box{Vec<D>::Constant(HUGE_VAL), Vec<D>::Constant(-HUGE_VAL)};
    const auto x = set.vectors<D>(fields::position);
    for (std::size_t i = 0; i < set.size(); ++i)
        if (keep(x[i])) box.min = box.min.cwiseMin(x[i]), box.max = box.max.cwiseMax(x[i]);
    return box;
}

template <int D>
BoundBox<D> positionBounds(const ParticleSet& set) {
    return positionBounds<D>(set, [](const Vec<D>&) { return true; });
}

}  // namespace sph
