#pragma once
// Description
//     The particle lattice of spacing dx that every set is cut from: points at
//     origin + (i + 1/2) dx in each direction, so that a box whose faces lie on lattice lines
//     holds exactly (L/dx)^D particles. Staggered: rows along the last (vertical) axis
//     alternate a half-spacing shift along the first axis. Cutting all sets from one lattice
//     keeps fluid, wall and body particles dx apart across every interface.

#include "core/Types.hpp"
#include "geometry/Shape.hpp"

#include <array>
#include <cmath>

namespace sph {

template <int D>
struct Lattice {
    Real dx = 1;
    Vec<D> origin = Vec<D>::Zero();
    bool staggered = false;

    //- Call f(point) for every lattice point in (a margin around) box
    template <class F>
    void forEach(const BoundBox<D>& box, F&& f) const {
        std::array<long, D> lo, hi, i;
        for (int d = 0; d < D; ++d) {
            lo[d] = static_cast<long>(std::floor((box.min[d] - origin[d]) / dx)) - 1;
            hi[d] = static_cast<long>(std::ceil((box.max[d] - origin[d]) / dx)) + 1;
            i[d] = lo[d];
        }
        while (true) {
            Vec<D> p;
            for (int d = 0; d < D; ++d) p[d] = origin[d] + (static_cast<Real>(i[d]) + 0.5) * dx;
            if (staggered && D > 1 && (i[D - 1] & 1)) p[0] += 0.5 * dx;
            f(static_cast<const Vec<D>&>(p));
            int d = 0;
            while (d < D && ++i[d] > hi[d]) i[d] = lo[d], ++d;
            if (d == D) break;
        }
    }
};

}  // namespace sph
