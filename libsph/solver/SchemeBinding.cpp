// Description
//     Binding the scheme of system/sphSchemes to the particle loops, once per run: the kernel,
//     the pressure-gradient form, the diffusion and viscosity variants are template
//     parameters of the passes, chosen here and stored as std::function members of the
//     Simulation, so that no choice is made per pair.

#include "boundaries/DynamicBoundary.hpp"
#include "boundaries/SolidLoads.hpp"
#include "kernels/Kernels.hpp"
#include "solver/Simulation.hpp"

#include "dictionary/Dictionary.hpp"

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
SolidArrays<D> Simulation<D>::solidArrays(std::size_t k) {
    ParticleSet& solid = sys_.solid(k);
    return SolidArrays<D>{solid.data("position"),  solid.data("velocity"),          solid.data("density"),
                          solid.data("pressure"),  viscousVelocity_[k].data(),      solid.size(),
                          bodies_.acceleration(k), bodies_.particleAcceleration(k), solid.data("normal")};
}

template <int D>
WallFluid<D> Simulation<D>::wallFluid(const FluidArrays<D>& f) const {
    WallFluid<D> w{&sys_.grid(), &sys_.fluidCells().start(), f, Vec<D>(gravity_ + bodyForce_), sys_.h(), &eos_};
    // with the fluid's mirror image across the symmetry plane (its state refreshed first)
    if (const Mirror* mirror = fluidImage()) w.imageView = mirror->fluid(), w.hasImage = true;
    return w;
}

template <int D>
void Simulation<D>::bindScheme() {
    walls_ = WallBoundarySelector<D>::New(
        Dictionary::read(case_.system("sphSchemes"), "sphSchemes").subDict("wallBoundary"), "type", scheme_.kernel);
    artificial_ = ArtificialViscosity{scheme_.alpha, scheme_.beta, eos_.c0, sys_.h()};
    const Real g = gravity_.norm();
    const Real B = eos_.rho0 * eos_.c0 * eos_.c0 / eos_.gamma;
    withKernel(scheme_.kernel, [&](auto kernel) {
        using K = decltype(kernel);
        kernelW_ = [k = KernelAt<K, D>(sys_.h())](Real r) { return k.W(r); };
        scheme_.shift.inverseWdx = 1 / KernelAt<K, D>(sys_.h()).W(sys_.dx());
        scheme_.shift.surfaceDivergence = scheme_.surfaceDivergence ? *scheme_.surfaceDivergence : 0.75 * D;
        densityGradient_ = [](const RatesInput<D>& in, Real* out) {
            computeRenormalisedDensityGradient<D, K>(in, out);
        };
        densitySum_ = [](const RatesInput<D>& in, bool normalised, Real* rho, NeighbourList<D>& list,
                         const ShiftSums<D>* shift) { computeDensitySum<D, K>(in, normalised, rho, list, shift); };
        withPressureGradient(scheme_.pressureGradient, [&](auto pg) {
            constexpr PressureGradientForm PG = decltype(pg)::value;
            solidLoads_ = [this](std::size_t k, const Vec<D>& reference) {
                ParticleSet& fluid = sys_.fluid();
                const ParticleSet& solid = sys_.solid(k);
                const LaminarViscosity laminar{nu_, sys_.h()};
                const bool viscous = scheme_.noSlip;
                const FluidArrays<D> f{fluid.data("position"), fluid.data("velocity"), fluid.data("density"),
                                       fluid.data("pressure"), fluid.data("mass"),     fluid.size()};
                // (with arkode the fluid is not in cell order: Simulation::solidLoads refuses)
                const WallImpact impact = wallImpact();
                auto loadsFrom = [&](const std::vector<Label>& start, const FluidArrays<D>& fluidArrays,
                                     const Real* fluidNormal, const Real* fluidNormalVelocity) {
                    return computeSolidLoads<D, K, PG>(
                        sys_.grid(), start, fluidArrays, sys_.solidCells(k).cellOfParticle(), solidArrays(k),
                        solid.data("mass"), sys_.h(), viscous && scheme_.artificial() ? &artificial_ : nullptr,
                        // the stress viscosity's walls act through Morris's pair term too
                        viscous && scheme_.newtonian() ? &laminar : nullptr, reference, impact, fluidNormal,
                        fluidNormalVelocity);
                };
                // the fluid particles' wall normals of the last acceleration pass (WallImpact.hpp)
                const bool normals = impact.on() && wallNormal_.size() == fluid.size() * D;
                SolidLoads<D> loads = loadsFrom(sys_.fluidCells().start(), f, normals ? wallNormal_.data() : nullptr,
                                                normals ? wallNormalVelocity_.data() : nullptr);
                // a set the symmetry plane cuts also feels the fluid's mirror image across it
                // (the image's pressure and density are those of the step's acceleration pass)
                if (const Mirror* mirror = fluidImage()) {
                    const FluidNeighbours<D> image = mirror->fluid();
                    // the image's contact: its particles' q n mirrored, v . n as theirs
                    std::vector<Real> imageNormal, imageNormalVelocity;
                    if (normals) {
                        imageNormal.resize(mirror->of.size() * D);
                        imageNormalVelocity.resize(mirror->of.size());
                        for (std::size_t q = 0; q < mirror->of.size(); ++q) {
                            for (int d = 0; d < D; ++d)
                                imageNormal[q * D + d] =
                                    (d == symmetry_.axis() ? -1 : 1) * wallNormal_[mirror->of[q] * D + d];
                            imageNormalVelocity[q] = wallNormalVelocity_[mirror->of[q]];
                        }
                    }
                    const SolidLoads<D> fromImage =
                        loadsFrom(*image.start, image.arrays, normals ? imageNormal.data() : nullptr,
                                  normals ? imageNormalVelocity.data() : nullptr);
                    loads.pressureForce += fromImage.pressureForce;
                    loads.viscousForce += fromImage.viscousForce;
                    loads.moment += fromImage.moment;
                }
                return loads;
            };
            withDiffusion(scheme_.diffusion, [&](auto dt) {
                constexpr DensityDiffusionType DT = decltype(dt)::value;
                DensityDiffusion<DT> diffusion;
                diffusion.coefficient = scheme_.delta * sys_.h() * eos_.c0;
                diffusion.g = g;
                diffusion.rho0 = eos_.rho0;
                diffusion.linearEquationOfState = eos_.type == EquationOfState::Type::linear;
                diffusion.B = diffusion.linearEquationOfState ? eos_.c0 * eos_.c0 : B;
                diffusion.inverseGamma = 1 / eos_.gamma;
                densityRate_ = [diffusion](const RatesInput<D>& in, Real* drho, NeighbourList<D>& list,
                                           const ShiftSums<D>* shift) {
                    computeDensityRate<D, K, DT>(in, diffusion, drho, list, shift);
                };
                const bool gas = eos_.gas();
                if (scheme_.laminar())
                    energyRateOf_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* r) {
                        computeEnergyRateOf<D, K, PG, ViscosityType::laminar>(in, list, w, r);
                    };
                else
                    energyRateOf_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, const Real* w, Real* r) {
                        computeEnergyRateOf<D, K, PG, ViscosityType::artificial>(in, list, w, r);
                    };
                if (scheme_.laminar() && gas)
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real* e) {
                        computeAcceleration<D, K, PG, ViscosityType::laminar, true>(in, list, a, e);
                    };
                else if (scheme_.laminar())
                    acceleration_ = [](const RatesInput<D>& in, const NeighbourList<D>& list, Real* a, Real*) {
                        computeAcceleration<D, K, PG, ViscosityType::laminar>(in, list, a);
                    };
                else if (scheme_.stress())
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

template void Simulation<1>::bindScheme();
template void Simulation<2>::bindScheme();
template void Simulation<3>::bindScheme();
template SolidArrays<1> Simulation<1>::solidArrays(std::size_t);
template WallFluid<1> Simulation<1>::wallFluid(const FluidArrays<1>&) const;
template WallFluid<2> Simulation<2>::wallFluid(const FluidArrays<2>&) const;
template WallFluid<3> Simulation<3>::wallFluid(const FluidArrays<3>&) const;
template SolidArrays<2> Simulation<2>::solidArrays(std::size_t);
template SolidArrays<3> Simulation<3>::solidArrays(std::size_t);

}  // namespace sph
