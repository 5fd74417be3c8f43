#pragma once
// Description
//     A wall boundary treatment (sphSchemes wallBoundary `type`): what the wall and body
//     particles' state is made of, for the fluid's passes to see. One class per treatment,
//     each in its own file, registered by name in WallBoundarySelector:
//       adami    AdamiWallBoundary.cpp: pressure extrapolated from the fluid before the
//                acceleration pass (AdamiWall.hpp); the walls' contact (WallImpact.hpp) applies
//       dynamic  DynamicWallBoundary.cpp: density from the continuity equation after the
//                density pass (DynamicBoundary.hpp)
//     The kernel is bound once, when the treatment is made.

#include "dictionary/Selector.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleViews.hpp"
#include "physics/EquationOfState.hpp"

#include <string>
#include <vector>

namespace sph {

//- The fluid as a wall boundary sees it
template <int D>
struct WallFluid {
    const CellGrid<D>* grid;
    const std::vector<Label>* start;  // the fluid's cells
    FluidArrays<D> fluid;
    Vec<D> gravity;  // with the body force
    Real h;
    const EquationOfState* eos;
    FluidNeighbours<D> imageView{};  // the fluid's mirror image across a symmetry plane,
    bool hasImage = false;  // where there is one
    const FluidNeighbours<D>* image() const { return hasImage ? &imageView : nullptr; }
};

template <int D>
class WallBoundary {
public:
    virtual ~WallBoundary() = default;
    //- Whether the solids' pressure comes from the fluid before each acceleration pass
    //  (then the mirror images of the solids are refreshed after it)
    virtual bool fromFluid() const = 0;
    //- Before the acceleration pass: solid set `solid` (its particles' cells in cellOfParticle)
    virtual void beforeAcceleration(const WallFluid<D>& f, const std::vector<long>& cellOfParticle,
                                    const SolidArrays<D>& solid) const {
        (void)f, (void)cellOfParticle, (void)solid;
    }
    //- After the density pass of a step dt
    virtual void afterDensity(const WallFluid<D>& f, const std::vector<long>& cellOfParticle,
                              const SolidArrays<D>& solid, Real dt) const {
        (void)f, (void)cellOfParticle, (void)solid, (void)dt;
    }
};

//- The wall boundaries' selection table, made with the kernel's name
template <int D>
using WallBoundarySelector = Selector<WallBoundary<D>, const std::string&>;

//- Registers a wall boundary T<D> of each dimension under its name (in T's own file)
template <template <int> class T>
using AddWallBoundary = AddInEveryDimension<WallBoundarySelector, T>;

}  // namespace sph
