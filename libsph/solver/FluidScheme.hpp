#pragma once
// Description
//     The scheme of system/sphSchemes bound to the particle loops once per run: the kernel, the
//     pressure-gradient form, the density diffusion and the viscosity are template parameters
//     of the passes (solver/FluidRates.hpp, boundaries/SolidLoads.hpp), chosen when the scheme
//     is made, so that no choice is made per pair. The run calls the passes through it:
//       densityRate      continuity (with diffusion), gathering the neighbour list
//       densitySum       summation density
//       densityGradient  the renormalised density gradient (antuono diffusion)
//       acceleration     pressure gradient, viscosity, walls and bodies (a gas: its energy rate)
//       energyRateOf     a gas: the energy equation's pair sum with the acceleration for v
//       solidLoads       the fluid's force and moment on one solid set

#include "boundaries/SolidLoads.hpp"
#include "physics/EquationOfState.hpp"
#include "solver/FluidRates.hpp"
#include "solver/SolverSettings.hpp"

#include <functional>

namespace sph {

template <int D>
class FluidScheme {
public:
    //- What the loads on one solid set are computed from: the fluid (in cell order) and the set
    struct LoadsInput {
        const CellGrid<D>& grid;
        const std::vector<Label>& fluidStart;  // the fluid's cell starts
        const FluidArrays<D>& fluid;
        const std::vector<long>& solidCells;  // each solid particle's cell
        const SolidArrays<D>& solid;
        const Real* solidMass;
        Vec<D> reference;  // the moment is about it
        WallImpact impact;  // the walls' contact, when on, with the fluid's q n and v . n
        const Real* fluidNormal = nullptr;
        const Real* fluidNormalVelocity = nullptr;
    };

    FluidScheme() = default;
    //- Bind the passes to the settings; h the smoothing length, g |gravity| (hydrostatic diffusion terms)
    FluidScheme(const SchemeSettings& scheme, const EquationOfState& eos, Real nu, Real h, Real g);

    Real W(Real r) const { return W_(r); }
    const ArtificialViscosity& artificial() const { return artificial_; }

    void densityRate(const RatesInput<D>& in, Real* drho, NeighbourList<D>& list, const ShiftSums<D>* shift) const {
        densityRate_(in, drho, list, shift);
    }
    void densitySum(const RatesInput<D>& in, bool normalised, Real* rho, NeighbourList<D>& list,
                    const ShiftSums<D>* shift) const {
        densitySum_(in, normalised, rho, list, shift);
    }
    void densityGradient(const RatesInput<D>& in, Real* gradient) const { densityGradient_(in, gradient); }
    //- a: the acceleration; e: a gas's energy rate (else unused, may be null)
    void acceleration(const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real* e) const {
        acceleration_(in, list, a, e);
    }
    void energyRateOf(const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* rate) const {
        energyRateOf_(in, list, w, rate);
    }
    SolidLoads<D> solidLoads(const LoadsInput& in) const { return solidLoads_(in); }

private:
    ArtificialViscosity artificial_;
    std::function<Real(Real)> W_;
    std::function<void(const RatesInput<D>&, Real*, NeighbourList<D>&, const ShiftSums<D>*)> densityRate_;
    std::function<void(const RatesInput<D>&, bool, Real*, NeighbourList<D>&, const ShiftSums<D>*)> densitySum_;
    std::function<void(const RatesInput<D>&, Real*)> densityGradient_;
    std::function<void(const RatesInput<D>&, const NeighbourList<D>&, Real*, Real*)> acceleration_;
    std::function<void(const RatesInput<D>&, const NeighbourList<D>&, const Real*, Real*)> energyRateOf_;
    std::function<SolidLoads<D>(const LoadsInput&)> solidLoads_;
};

}  // namespace sph
