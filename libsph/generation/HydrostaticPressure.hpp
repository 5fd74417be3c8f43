#pragma once
// Description
//     Initial pressure, density and mass of generated particles. Gravity off: p = backgroundPressure,
//     rho = rho0. Gravity on (g = |gravity|, height z = -gravity.x / g):
//       fluid:        p = pb + rho0 g (z_s - z), z_s the region's free surface level
//                     (freeSurface, or the top of the region's particles + dx/2);
//       walls/bodies: the nearest fluid particle f within (layers + 1) dx, continued
//                     hydrostatically, p = p_f + rho0 g (z_f - z), at least pb; pb if none.
//     Density is the equation of state's inverse of p, and mass rho dx^D (volume dx^D).
//     An ideal gas starts at rho0 and backgroundPressure, with e = p / ((gamma - 1) rho0).

#include "generation/GenerationSpec.hpp"
#include "particles/ParticleSet.hpp"

#include <vector>

namespace sph {

//- sets[0] is the fluid; regionOf[i] is the fluid region of fluid particle i
template <int D>
void setInitialPressure(const GenerationSpec<D>& spec, const std::vector<int>& regionOf,
                        std::vector<ParticleSet>& sets);

}  // namespace sph
