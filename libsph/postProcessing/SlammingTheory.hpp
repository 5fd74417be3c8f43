#pragma once
// Description
//     Slamming loads of bodies entering calm water at speed V (2D sections per unit length;
//     inviscid, incompressible, no gravity); tau is the time since first contact.
//     Wedge of deadrise beta:
//       Wagner (1932)      C_F = F / (rho V^3 tau) = pi^3 / (4 tan^2 beta),  Cp_max = pi^2 / (4 tan^2 beta),
//                          wetted half-width c = pi V tau / (2 tan beta)
//       von Karman (1929)  C_F = pi / tan^2 beta,  c = V tau / tan beta
//       Zhao & Faltinsen (1993, J. Fluid Mech. 246), the similarity solution: at 30 degrees
//                          Cp_max = 6.927, z_max / (V tau) = 0.4243, C_F = 14.139
//     Circular cylinder of diameter D, penetration d = V tau:
//       von Karman  Cs = F / (0.5 rho D V^2) = pi;  Wagner  Cs = 2 pi (both for small d / D)
//       Campbell & Weynberg (1980), the empirical curve  Cs = 5.15 / (1 + 19 d / D) + 0.55 d / D
//     At a varying speed V(t) (a free drop) the momentum form of the same theories,
//     F = d(m_a V)/dt with the added mass m_a = rho pi c^2 / 2 of the wetted half-width c
//     (c proportional to the depth zeta for a wedge, c^2 to zeta for a cylinder), gives
//       wedge     F = C_F rho (V^2 zeta + zeta^2 dV/dt / 2)
//       cylinder  F = Cs 0.5 rho D (V^2 + zeta dV/dt)
//     with the constant-speed coefficients above (von Karman 1929's own use of it is the drop
//     of a seaplane float); at constant V they are the formulas above (zeta = V tau).
//     Axisymmetric bodies (3D), the flat-disc theories (von Karman 1929 without pile-up,
//     Wagner's pile-up condition in its axisymmetric form; Faltinsen & Zhao; Korobkin, Eur. J.
//     Appl. Math. 15, 2004): the wetted part a disc of radius c on the calm surface, added
//     mass m_a = (4/3) rho c^3, F = d(m_a V)/dt = (4/3) rho c^3 dV/dt + 4 rho c^2 V dc/dt.
//       sphere of radius R  c^2 = k R zeta, k = 3 (Wagner), 2 (von Karman): at constant V
//                           Cs = F / (0.5 rho pi R^2 V^2) = 6.616 sqrt(V tau / R) (Wagner),
//                           3.601 sqrt(V tau / R) (von Karman), valid for tau V / R < 0.01-0.02
//       cone of deadrise beta  c = k zeta / tan(beta), k = 4/pi (Wagner), 1 (von Karman): at
//                           constant V  F tan^3(beta) / (rho V^4 tau^2) = 256/pi^3 = 8.256
//                           (Wagner), 4 (von Karman); Wagner's Cp_max = 16 / (pi^2 tan^2 beta)

#include "core/Types.hpp"

#include <cmath>
#include <optional>

namespace sph::slamming {

struct WedgeSimilarity {
    Real CpMax, zMax, CF;  // zMax: spray-root height above the calm surface over V tau
};

inline Real wagnerWedgeCF(Real beta) { return std::pow(M_PI, 3) / (4 * std::pow(std::tan(beta), 2)); }
inline Real wagnerWedgeCpMax(Real beta) { return M_PI * M_PI / (4 * std::pow(std::tan(beta), 2)); }
//- Height of Wagner's wetted edge above the calm surface over V tau: pi/2 - 1
inline Real wagnerWedgeZMax() { return M_PI / 2 - 1; }
inline Real vonKarmanWedgeCF(Real beta) { return M_PI / std::pow(std::tan(beta), 2); }
//- The Zhao-Faltinsen values where tabulated (deadrise within 0.5 degrees of 30)
inline std::optional<WedgeSimilarity> zhaoFaltinsen(Real beta) {
    if (std::fabs(beta * 180 / M_PI - 30) <= 0.5) return WedgeSimilarity{6.927, 0.4243, 14.139};
    return std::nullopt;
}

//- The momentum theories' force at speed V, its rate dVdt (downward positive) and depth zeta
inline Real wedgeForce(Real CF, Real rho, Real V, Real dVdt, Real zeta) {
    return CF * rho * (V * V * zeta + 0.5 * zeta * zeta * dVdt);
}
inline Real cylinderForce(Real Cs, Real rho, Real D, Real V, Real dVdt, Real zeta) {
    return Cs * 0.5 * rho * D * (V * V + zeta * dVdt);
}

//- The flat-disc force of a wetted radius c growing at dc/dt, at speed V and its rate dV/dt
inline Real diskForce(Real rho, Real c, Real dcdt, Real V, Real dVdt) {
    return 4.0 / 3.0 * rho * c * c * c * dVdt + 4 * rho * c * c * V * dcdt;
}
//- A sphere's flat-disc force, c^2 = k R zeta (k = 3 Wagner, 2 von Karman)
inline Real sphereForce(Real k, Real rho, Real R, Real V, Real dVdt, Real zeta) {
    if (!(zeta > 0)) return 0;
    const Real c = std::sqrt(k * R * zeta);
    return diskForce(rho, c, k * R * V / (2 * c), V, dVdt);
}
//- A cone's flat-disc force, c = k zeta / tan(beta) (k = 4/pi Wagner, 1 von Karman)
inline Real coneForce(Real k, Real rho, Real beta, Real V, Real dVdt, Real zeta) {
    const Real c = k * zeta / std::tan(beta);
    return diskForce(rho, c, k * V / std::tan(beta), V, dVdt);
}
//- A sphere's Cs / sqrt(zeta / R) at constant speed: 4 k^(3/2) / pi (k = 3: 6.616; k = 2: 3.601)
inline Real sphereCsOverRootDepth(Real k) { return 4 * k * std::sqrt(k) / M_PI; }
inline Real wagnerConeCoefficient() { return 256 / std::pow(M_PI, 3); }
inline Real vonKarmanConeCoefficient() { return 4; }
inline Real wagnerConeCpMax(Real beta) { return 16 / (M_PI * M_PI * std::pow(std::tan(beta), 2)); }

inline Real vonKarmanCylinderCs() { return M_PI; }
inline Real wagnerCylinderCs() { return 2 * M_PI; }
inline Real campbellWeynbergCs(Real penetrationOverDiameter) {
    return 5.15 / (1 + 19 * penetrationOverDiameter) + 0.55 * penetrationOverDiameter;
}

}  // namespace sph::slamming
