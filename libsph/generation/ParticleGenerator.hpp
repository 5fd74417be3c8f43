#pragma once
// Description
//     Builds the initial particle sets of a case from its GenerationSpec:
//       fluid  - lattice points inside the fluid regions, minus subtracted shapes and bodies;
//       walls  - lattice points outside the tank within `layers` dx of its surface
//                (none above an open top);
//       <body> - for each rigid body, lattice points inside its shape within `layers` dx of
//                its surface, with the body's referencePoint as a set attribute.
//     Every particle has the volume of its lattice cell, m / rho = dx^D: mass rho0 dx^D
//     without gravity, rho dx^D with the hydrostatic density rho (so that the volumes the SPH
//     sums use match the particle spacing; with rho0 dx^D a still column is out of balance by
//     the compression, about 1% at the bottom of a 0.9 m tank at c0 = 10 sqrt(gH), and
//     settles with sloshing). Every set carries dx as its particleSpacing attribute. Walls and bodies carry the unit normal of the solid
//     surface pointing into the fluid. With gravity on, fluid pressure is hydrostatic below
//     each region's free surface, walls and bodies take the pressure of the nearest fluid
//     particle continued hydrostatically, and density follows from the equation of state.
//     Bad geometry (fluid outside the tank, overlapping bodies, a body in a wall, an empty
//     region) throws an Error naming the dictionary entry.

#include "generation/GenerationSpec.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace sph {

//- showProgress: print the share of lattice points visited, in tenths
template <int D>
std::vector<ParticleSet> generateParticles(const GenerationSpec<D>& spec, bool showProgress = false);

//- What generating will take, known before anything is generated: the lattice points
//  visited and an upper bound on the particles (every fluid region's and body's bounding
//  box full, the tank's wall shell)
struct GenerationEstimate {
    double latticePoints = 0, particles = 0;
    //- Peak memory of sphGenerate per particle [bytes], measured (etc/doc/performance.md)
    static constexpr double bytesPerParticle(int dimension) { return dimension == 3 ? 400 : 300; }
};

template <int D>
GenerationEstimate estimateGeneration(const GenerationSpec<D>& spec);

}  // namespace sph
