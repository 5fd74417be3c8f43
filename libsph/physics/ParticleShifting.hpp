#pragma once
// Description
//     Particle shifting: after each step every fluid particle is moved a little down the
//     gradient of the particle concentration, which keeps the particles from clustering
//     along streamlines and from opening voids where the pressure is negative (the tensile
//     instability). The shift of Sun et al. 2017 (delta+-SPH, CMAME 315), itself Lind et
//     al.'s 2012 Fickian shift with a tensile term:
//       delta r_i = -A h U dt sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j
//     U the largest fluid speed and dt the step: Sun et al.'s CFL Ma (2h)^2 is 4 h U dt at
//     dt = CFL h / c0, so A = 4 is their shift; R = 0.2, n = 4 their tensile term. The sum
//     runs over fluid and solid neighbours (walls, bodies, mirror images), so a particle is
//     not pushed into a wall. The shifted particle carries the velocity and density of its
//     new place, to first order (Lind et al. 2012): phi_i += delta r_i . grad phi_i, with
//     grad phi_i = sum_j (phi_j - phi_i) grad_i W_ij V_j (fluid neighbours, and for the
//     velocity the no-slip walls' extrapolated velocity). Without it a shift drags the
//     velocity along, a numerical viscosity: the Re = 100 cavity's centreline extrema fell
//     by 7% at dx = L / 100.
//     At the free surface the kernel support is truncated and the concentration gradient
//     points out of the fluid whatever the particle order: there the shift keeps only its
//     part along the surface, (I - n n) delta r, with n = -grad C / |grad C|, where the
//     divergence of the position, div r_i = -sum_j r_ij . grad_i W_ij V_j (= D in the bulk),
//     is below surfaceDivergence. No shift exceeds maxShift dx per step.
//     (sphSchemes: shifting {type: none | fickian, coefficient, maxShift, surfaceDivergence})

#include "core/Types.hpp"

#include <cmath>

namespace sph {

struct ParticleShifting {
    Real coefficient = 4;  // A
    Real R = 0.2;  // tensile term
    Real maxShift = 0.1;  // in dx, per step
    Real surfaceDivergence = 1.5;  // div r below this: a particle at the free surface
    Real inverseWdx = 1;  // 1 / W(dx)

    //- The running sums of a particle: the concentration gradient with and without the
    //  tensile term, and the divergence of the position
    template <int D>
    struct Sums {
        Vec<D> gradient = Vec<D>::Zero(), plain = Vec<D>::Zero();
        Real divergence = 0;
        Eigen::Matrix<Real, D, D> velocityGradient = Eigen::Matrix<Real, D, D>::Zero();  // (grad v)_ab = d v_b / d x_a
        Vec<D> densityGradient = Vec<D>::Zero();
    };

    //- Add neighbour j's velocity difference v_j - v_i and density difference to the gradients
    template <int D>
    static void addDifferences(Sums<D>& s, Real volumeJ, const Vec<D>& gradW, const Vec<D>* vJI, const Real* rhoJI) {
        if (vJI) s.velocityGradient += (volumeJ * gradW) * vJI->transpose();
        if (rhoJI) s.densityGradient += (volumeJ * *rhoJI) * gradW;
    }

    //- Add neighbour j (volume V_j, kernel value W_ij, r_ij, grad_i W_ij) to the sums
    template <int D>
    void add(Sums<D>& s, Real volumeJ, Real W, const Vec<D>& rIJ, const Vec<D>& gradW) const {
        const Real q = W * inverseWdx, q2 = q * q;
        s.gradient += (volumeJ * (1 + R * q2 * q2)) * gradW;
        s.plain += volumeJ * gradW;
        s.divergence -= volumeJ * rIJ.dot(gradW);
    }

    //- The same sums as lanes of partial sums, for the vectorised pair loops: term c of lane l
    //  in s[c][l] (gradient, plain, divergence, density gradient, velocity gradient column by
    //  column); total adds the lanes into a Sums
    template <int D, int L>
    struct Lanes {
        static constexpr int count = 3 * D + 1 + D * D;
        Real s[count][L] = {};
        void addTo(Sums<D>& sums) const {
            Real t[count];
            for (int c = 0; c < count; ++c) {
                t[c] = 0;
                for (int l = 0; l < L; ++l) t[c] += s[c][l];
            }
            for (int a = 0; a < D; ++a) {
                sums.gradient[a] += t[a];
                sums.plain[a] += t[D + a];
                sums.densityGradient[a] += t[2 * D + 1 + a];
                for (int b = 0; b < D; ++b) sums.velocityGradient(a, b) += t[3 * D + 1 + a + b * D];
            }
            sums.divergence += t[2 * D];
        }
    };
    //- A fluid neighbour into lane l: add and addDifferences in one (v_j - v_i, rho_j - rho_i)
    template <int D, int L>
    void add(Lanes<D, L>& s, std::size_t l, Real volumeJ, Real W, const Real* rIJ, const Real* gradW, const Real* vJI,
             Real rhoJI) const {
        const Real q = W * inverseWdx, q2 = q * q, tensile = volumeJ * (1 + R * q2 * q2);
        Real rDotGradW = 0;
        for (int a = 0; a < D; ++a) {
            s.s[a][l] += tensile * gradW[a];
            s.s[D + a][l] += volumeJ * gradW[a];
            s.s[2 * D + 1 + a][l] += volumeJ * rhoJI * gradW[a];
            for (int b = 0; b < D; ++b) s.s[3 * D + 1 + a + b * D][l] += volumeJ * gradW[a] * vJI[b];
            rDotGradW += rIJ[a] * gradW[a];
        }
        s.s[2 * D][l] -= volumeJ * rDotGradW;
    }

    //- The shift of a particle from its sums; hUdt = h U dt, dx the particle spacing
    template <int D>
    Vec<D> shift(const Sums<D>& s, Real hUdt, Real dx) const {
        Vec<D> dr = -(coefficient * hUdt) * s.gradient;
        if (s.divergence < surfaceDivergence) {
            const Real norm = s.plain.norm();
            if (norm > 0) {
                const Vec<D> n = -s.plain / norm;
                dr -= dr.dot(n) * n;
            } else {
                dr.setZero();
            }
        }
        const Real length = dr.norm(), limit = maxShift * dx;
        if (length > limit) dr *= limit / length;
        return dr;
    }
};

}  // namespace sph
