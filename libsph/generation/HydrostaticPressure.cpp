#include "generation/HydrostaticPressure.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace sph {

namespace {

// Fluid particles binned in cells of the search radius, for nearest-particle queries
template <int D>
class NearestFluid {
public:
    NearestFluid(const ParticleSet& fluid, Real radius) : x_(fluid.vectors<D>(fields::position)), radius_(radius) {
        for (std::size_t i = 0; i < fluid.size(); ++i) cells_[key(cell(x_[i]))].push_back(i);
    }
    //- Index of the nearest fluid particle within the radius, or -1
    long find(const Vec<D>& p) const {
        const auto c = cell(p);
        long best = -1;
        Real bestDistance = radius_;
        std::array<long, D> offset;
        offset.fill(-1);
        while (true) {
            std::array<long, D> n;
            for (int d = 0; d < D; ++d) n[d] = c[d] + offset[d];
            if (auto it = cells_.find(key(n)); it != cells_.end())
                for (std::size_t j : it->second) {
                    const Real r = (x_[j] - p).norm();
                    if (r <= bestDistance) bestDistance = r, best = static_cast<long>(j);
                }
            int d = 0;
            while (d < D && ++offset[d] > 1) offset[d] = -1, ++d;
            if (d == D) break;
        }
        return best;
    }

private:
    std::array<long, D> cell(const Vec<D>& p) const {
        std::array<long, D> c;
        for (int d = 0; d < D; ++d) c[d] = static_cast<long>(std::floor(p[d] / radius_));
        return c;
    }
    static long long key(const std::array<long, D>& c) {
        long long k = 0;
        for (int d = 0; d < D; ++d) k = k * 2000003LL + (c[d] + 1000000);
        return k;
    }
    VectorView<D, const Real> x_;
    Real radius_;
    std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

template <int D>
void setInitialPressure(const GenerationSpec<D>& spec, const std::vector<int>& regionOf,
                        std::vector<ParticleSet>& sets) {
    const EquationOfState& eos = spec.eos;
    const Real pb = eos.backgroundPressure;
    const Real g = spec.gravity.norm();
    const Real cellVolume = std::pow(spec.dx(), D);
    if (eos.gas()) {
        // a gas region starts at its density and pressure (absent: rho0 and the background
        // pressure), e = p / ((gamma - 1) rho), each particle of mass rho spacing^D
        for (auto& set : sets) {
            if (set.kind() != SetKind::fluid)
                fail(
                    "the idealGas equation of state runs without walls or bodies so far: remove the tank walls "
                    "(or make their axes periodic) and the bodies");
            Field& e = set.addField("internalEnergy", "J/kg", 1);
            for (std::size_t i = 0; i < set.size(); ++i) {
                const FluidRegion<D>& region = spec.fluid[regionOf[i]];
                const Real rho = region.density.value_or(eos.rho0), p = region.pressure.value_or(pb);
                set.data(fields::pressure)[i] = p;
                set.data(fields::density)[i] = rho;
                set.data(fields::mass)[i] = rho * std::pow(region.spacing.value_or(spec.dx()), D);
                e.values[i] = eos.gasEnergy(p, rho);
            }
        }
        return;
    }
    auto setState = [&](ParticleSet& set, std::size_t i, Real p) {
        set.data(fields::pressure)[i] = p;
        set.data(fields::density)[i] = eos.density(p);
        // the particle's volume m / rho stays the lattice cell dx^D
        set.data(fields::mass)[i] = eos.density(p) * cellVolume;
    };
    if (g == 0) {
        for (auto& set : sets)
            for (std::size_t i = 0; i < set.size(); ++i) setState(set, i, pb);
        return;
    }
    const Vec<D> up = -spec.gravity / g;
    ParticleSet& fluid = sets[0];
    auto height = [&](const ParticleSet& set, std::size_t i) {
        return up.dot(Vec<D>(set.vectors<D>(fields::position)[i]));
    };

    std::vector<Real> level(spec.fluid.size(), -std::numeric_limits<Real>::infinity());
    for (std::size_t i = 0; i < fluid.size(); ++i)
        level[regionOf[i]] = std::max(level[regionOf[i]], height(fluid, i) + Real(0.5) * spec.dx());
    for (std::size_t r = 0; r < spec.fluid.size(); ++r)
        if (spec.fluid[r].freeSurface) level[r] = *spec.fluid[r].freeSurface;
    for (std::size_t i = 0; i < fluid.size(); ++i)
        setState(fluid, i, pb + eos.rho0 * g * std::max<Real>(0, level[regionOf[i]] - height(fluid, i)));

    const NearestFluid<D> nearest(fluid, (spec.layers + 1) * spec.dx());
    for (std::size_t s = 1; s < sets.size(); ++s)
        for (std::size_t i = 0; i < sets[s].size(); ++i) {
            const long f = nearest.find(sets[s].vectors<D>(fields::position)[i]);
            Real p = pb;
            if (f >= 0)
                p = std::max(pb,
                             fluid.data(fields::pressure)[f] + eos.rho0 * g * (height(fluid, f) - height(sets[s], i)));
            setState(sets[s], i, p);
        }
}

template void setInitialPressure<1>(const GenerationSpec<1>&, const std::vector<int>&, std::vector<ParticleSet>&);
template void setInitialPressure<2>(const GenerationSpec<2>&, const std::vector<int>&, std::vector<ParticleSet>&);
template void setInitialPressure<3>(const GenerationSpec<3>&, const std::vector<int>&, std::vector<ParticleSet>&);

}  // namespace sph
