#pragma once
// Description
//     Views of particle arrays that the neighbour passes read and write: the fluid's state
//     (in cell order), the fluid with the cell index that finds it, a wall or body set with
//     its extrapolated pressure and the velocity its viscous terms see.

#include "core/ThreadSplit.hpp"
#include "core/Types.hpp"

#include <vector>

namespace sph {

template <int D>
struct FluidArrays {
    const Real *x, *v, *rho, *p, *m;
    std::size_t n;
    const Real* c = nullptr;  // speed of sound per particle (a gas); nullptr: the constant c0
};

//- Fluid particles with the cell index that finds them (the fluid's mirror image: its own)
template <int D>
struct FluidNeighbours {
    const std::vector<Label>* start;
    FluidArrays<D> arrays;
};

template <int D>
struct SolidArrays {
    const Real *x, *v;
    Real *rho, *p;
    Real* viscousVelocity;  // out: the velocity the viscous terms see (D per particle)
    std::size_t n;
    Vec<D> acceleration = Vec<D>::Zero();  // of the solid (moving bodies)
    const Real* particleAcceleration = nullptr;  // per particle (a turning body), else the above
    const Real* normal = nullptr;  // into the fluid (D per particle)
    ThreadSplit* split = nullptr;  // how a pass over the set deals its particles to the threads (kept by the run)
};

}  // namespace sph
