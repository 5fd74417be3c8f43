#pragma once
// Description
//     Prescribed rigid translation of a body (constant/bodies `motion`), as a function of the
//     simulated time t: its displacement over a step, its velocity and its acceleration (the
//     acceleration enters the wall boundary's pressure extrapolation, AdamiWall.hpp).
//       constantVelocity  v(t) = V
//       surfaceVelocity   the body stays, its surface slides at V (a lid): particle velocity V,
//                         displacement 0
//       velocityTable     v(t) linear between rows (times, velocities); before the first row
//                         the first velocity, after the last the last
//       sinusoidal        d(t) = A [sin(2 pi f t + phi) - sin(phi)]: starts where generated,
//                         v = 2 pi f A cos(2 pi f t + phi), a = -(2 pi f)^2 A sin(2 pi f t + phi)
//     A step's displacement is exact for the constant and sinusoidal motions and uses the
//     mid-step velocity for the table (exact within a segment, second order across a row).
//     A moving body may also turn about its reference point (`rotation`; in 3D about a
//     fixed `axis`; free bodies turn through the same turns()/turn() interface, FreeBody.hpp):
//       constantRate      omega(t) = Omega
//       sinusoidal        theta(t) = A [sin(2 pi f t + phi) - sin(phi)]
//     angles counterclockwise; a particle at r from the reference point moves at
//     V + omega z x r and accelerates at A + alpha z x r - omega^2 r.

#include "bodies/RigidRotation.hpp"
#include "dictionary/Selector.hpp"
#include "core/Types.hpp"

#include <memory>
#include <vector>

namespace sph {

class Dictionary;
class ParticleSet;

//- Turning of a body about its reference point (2D): rate, its derivative, angle turned
class AngularMotion {
public:
    virtual ~AngularMotion() = default;
    virtual Real rate(Real t) const = 0;  // [rad/s]
    virtual Real acceleration(Real t) const = 0;
    virtual Real angle(Real t0, Real t1) const = 0;  // turned from t0 to t1 [rad]
};

template <int D>
class BodyMotion {
public:
    virtual ~BodyMotion() = default;
    virtual Vec<D> velocity(Real t) const = 0;
    virtual Vec<D> acceleration(Real t) const = 0;
    //- Displacement from t0 to t1
    virtual Vec<D> displacement(Real t0, Real t1) const { return (t1 - t0) * velocity(0.5 * (t0 + t1)); }
    //- Whether the body moves through the fluid (false: only its surface slides)
    virtual bool translates() const { return true; }
    //- The velocity of the body's particle at x (before any turn): velocity(t), except
    //  where only part of a surface slides
    virtual Vec<D> velocityAt(const Vec<D>& x, Real t) const {
        (void)x;
        return velocity(t);
    }
    //- The turning about the reference point (nullptr: none), a prescribed rate of turn
    //  about z (2D) or about a fixed axis (3D, a unit vector)
    std::unique_ptr<AngularMotion> rotation;
    Eigen::Matrix<Real, 3, 1> rotationAxis = Eigen::Matrix<Real, 3, 1>::UnitZ();

    //- Whether the body turns about its reference point, its angular velocity and
    //  acceleration at t, and the turn from t0 to t1 (about the reference point after the
    //  step's displacement): the prescribed rotation's, or a free body's (FreeBody.hpp)
    virtual bool turns() const { return rotation != nullptr; }
    virtual AxialVector<D> angularVelocity(Real t) const {
        return rotation ? about(rotation->rate(t)) : AxialVector<D>::Zero();
    }
    virtual AxialVector<D> angularAcceleration(Real t) const {
        return rotation ? about(rotation->acceleration(t)) : AxialVector<D>::Zero();
    }
    virtual Rotation<D> turn(Real t0, Real t1) const {
        if (rotation) {
            if constexpr (D == 2) return planeRotation(rotation->angle(t0, t1));
            if constexpr (D == 3)
                return Eigen::AngleAxis<Real>(rotation->angle(t0, t1), rotationAxis).toRotationMatrix();
        }
        (void)t0, (void)t1;
        return Rotation<D>::Identity();
    }

private:
    //- A rate about the rotation's axis as an axial vector
    AxialVector<D> about(Real rate) const {
        if constexpr (D == 3)
            return rate * rotationAxis;
        else
            return AxialVector<D>::Constant(rate);
    }
};

//- What a body's motion is made from besides its `motion` entry: the body's particles, gravity,
//  and the symmetry plane's axis where the case holds half of the body (-1: none). The
//  prescribed motions need none of it (body nullptr); a free body does (FreeBody.hpp).
template <int D>
struct BodyMotionContext {
    const ParticleSet* body = nullptr;
    Vec<D> gravity = Vec<D>::Zero();
    int halvedAxis = -1;  // the axis normal to the symmetry plane that cuts the body; -1 none, -2 two planes
};

//- The body motions' run-time selection table (nullptr made: fixed). Each motion registers
//  its `type` in its own file: the prescribed ones in BodyMotion.cpp, free in FreeBody.cpp.
template <int D>
using BodyMotionSelector = Selector<BodyMotion<D>, const Dictionary&, const BodyMotionContext<D>&>;

//- Registers a body motion T<D> of each dimension, made from (the motion entry, the context),
//  under its type name (in T's own file)
template <template <int> class T>
using AddBodyMotion = AddInEveryDimension<BodyMotionSelector, T>;

//- The prescribed turns' selection table (a motion's `rotation` type), made from the entry;
//  registered in BodyMotion.cpp
using AngularMotionSelector = Selector<AngularMotion, const Dictionary&>;

//- The motion a constant/bodies `motion` entry describes, with its prescribed `rotation`;
//  nullptr for `fixed`
template <int D>
std::unique_ptr<BodyMotion<D>> makeBodyMotion(const Dictionary& motion, const BodyMotionContext<D>& context = {});

}  // namespace sph
