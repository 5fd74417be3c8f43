#include "solver/FluidScheme.hpp"

#include "kernels/Kernels.hpp"

#include <type_traits>

namespace sph {

namespace {

template <class F>
decltype(auto) withPressureGradient(PressureGradientForm form, F&& f) {
    if (form == PressureGradientForm::squared)
        return f(std::integral_constant<PressureGradientForm, PressureGradientForm::squared>{});
    return f(std::integral_constant<PressureGradientForm, PressureGradientForm::symmetric>{});
}

template <class F>
decltype(auto) withDiffusion(DensityDiffusionType type, F&& f) {
    using T = DensityDiffusionType;
    if (type == T::none) return f(std::integral_constant<T, T::none>{});
    if (type == T::molteniColagrossi) return f(std::integral_constant<T, T::molteniColagrossi>{});
    if (type == T::antuono) return f(std::integral_constant<T, T::antuono>{});
    return f(std::integral_constant<T, T::fourtakas>{});
}

}  // namespace

template <int D>
FluidScheme<D>::FluidScheme(const SchemeSettings& scheme, const EquationOfState& eos, Real nu, Real h, Real g)
    : artificial_{scheme.alpha, scheme.beta, eos.c0, h} {
    const Real B = eos.rho0 * eos.c0 * eos.c0 / eos.gamma;
    withKernel(scheme.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        W_ = [k = KernelAt<K, D>(h)](Real r) { return k.W(r); };
        densityGradient_ = [](const RatesInput<D>& in, Real* out) {
            computeRenormalisedDensityGradient<D, K>(in, out);
        };
        densitySum_ = [](const RatesInput<D>& in, bool normalised, Real* rho, NeighbourList<D>& list,
                         const ShiftSums<D>* shift) { computeDensitySum<D, K>(in, normalised, rho, list, shift); };
        withPressureGradient(scheme.pressureGradient, [&](auto pg) {
            constexpr PressureGradientForm PG = decltype(pg)::value;
            // walls with the viscous term on (noSlip): the artificial viscosity, or Morris's pair
            // term for the laminar and stress viscosities
            const bool viscous = scheme.noSlip;
            const bool artificial = viscous && scheme.artificial(), laminar = viscous && scheme.newtonian();
            solidLoads_ = [artificial, laminar, h, a = artificial_, l = LaminarViscosity{nu, h}](const LoadsInput& in) {
                return computeSolidLoads<D, K, PG>(in.grid, in.fluidStart, in.fluid, in.solidCells, in.solid,
                                                   in.solidMass, h, artificial ? &a : nullptr, laminar ? &l : nullptr,
                                                   in.reference, in.impact, in.fluidNormal, in.fluidNormalVelocity);
            };
            withDiffusion(scheme.diffusion, [&](auto dt) {
                constexpr DensityDiffusionType DT = decltype(dt)::value;
                DensityDiffusion<DT> diffusion;
                diffusion.coefficient = scheme.delta * h * eos.c0;
                diffusion.g = g;
                diffusion.rho0 = eos.rho0;
                diffusion.linearEquationOfState = eos.type == EquationOfState::Type::linear;
                diffusion.B = diffusion.linearEquationOfState ? eos.c0 * eos.c0 : B;
                diffusion.inverseGamma = 1 / eos.gamma;
                densityRate_ = [diffusion](const RatesInput<D>& in, Real* drho, NeighbourList<D>& list,
                                           const ShiftSums<D>* shift) {
                    computeDensityRate<D, K, DT>(in, diffusion, drho, list, shift);
                };
                const bool gas = eos.gas();
                if (scheme.laminar())
                    energyRateOf_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* r) {
                        computeEnergyRateOf<D, K, PG, ViscosityType::laminar>(in, list, w, r);
                    };
                else
                    energyRateOf_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* r) {
                        computeEnergyRateOf<D, K, PG, ViscosityType::artificial>(in, list, w, r);
                    };
                if (scheme.laminar() && gas)
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real* e) {
                        computeAcceleration<D, K, PG, ViscosityType::laminar, true>(in, list, a, e);
                    };
                else if (scheme.laminar())
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real*) {
                        computeAcceleration<D, K, PG, ViscosityType::laminar>(in, list, a);
                    };
                else if (scheme.stress())
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real*) {
                        computeAcceleration<D, K, PG, ViscosityType::stress>(in, list, a);
                    };
                else if (gas)
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real* e) {
                        computeAcceleration<D, K, PG, ViscosityType::artificial, true>(in, list, a, e);
                    };
                else
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real*) {
                        computeAcceleration<D, K, PG, ViscosityType::artificial>(in, list, a);
                    };
            });
        });
    });
}

template class FluidScheme<1>;
template class FluidScheme<2>;
template class FluidScheme<3>;

}  // namespace sph
