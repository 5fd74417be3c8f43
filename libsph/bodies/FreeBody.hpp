#pragma once
// Description
//     A free rigid body (constant/bodies motion `free`): its centre of mass c, velocity v,
//     orientation and angular velocity omega follow Newton's and Euler's equations
//       m dv/dt = F_fluid + m g + F_external - k (c - c_anchor) - b v,   dc/dt = v
//       2D: I domega/dt = M_fluid,                                      dtheta/dt = omega
//       3D: I_w domega/dt = M_fluid - omega x (I_w omega), I_w = R I R^T, dq/dt = (0, omega) q / 2
//     in the degrees of freedom listed as free (the others are held: no velocity there; in
//     3D the rotation is free about all three axes, about one fixed axis (rotationX, Y or Z:
//     (e . I_w e) alpha = M . e), or held), with I the inertia tensor in
//     the axes the body had when generated, R(q) its turn since then and omega in the
//     fixed axes (bodies/RigidRotation.hpp). Integrated by SUNDIALS ARKODE (ERKStep,
//     adaptive 4th-order Runge-Kutta with error control) over each fluid step; the
//     quaternion is normalised after each step. Coupling with the fluid's kick-drift-kick step: the
//     body is advanced from t to t + dt in the drift, under the fluid force and moment of
//     the end of the previous step (the pressure of the state at t) held over the step, and
//     gravity, spring and external force evaluated along the step. The fluid force enters
//     to first order in dt (an explicit staggered coupling, as in other weakly compressible
//     SPH codes); the analytic forces to the integrator's tolerance (a body under a spring or
//     gravity alone follows the closed-form motion; a torque-free body keeps its angular
//     momentum and energy, and a symmetric one precesses at the closed-form rate: tests).
//     The body's particles move rigidly with it: the motion is given to the solver as that
//     of its reference point (velocity v + omega x r, acceleration a + alpha x r +
//     omega x (omega x r), r from c to the reference point) and the turn about it, so walls,
//     sensors and loads treat free and prescribed bodies alike.
//     Where a symmetry plane cuts the body, the case holds half of it: the fluid force on
//     the half is doubled along the plane, the moment about the plane's normal doubled (the
//     other components cancel); the motion across the plane must be held, and the body may
//     turn only about the normal (3D: rotationX/Y/Z, e.g. a half hull pitching).
//     Its state (c, v, orientation, omega, the fluid force and moment) is kept in the body
//     set's attributes, so a run restarted from a written time continues the same trajectory; the
//     values in constant/bodies are those at the start of a case fresh from sphGenerate.
//     Every step appends a row to postProcessing/bodies/<startTime>/<body>.dat.

#include "bodies/BodyMotion.hpp"
#include "ode/ArkodeIntegrator.hpp"
#include "io/TableFile.hpp"
#include "particles/ParticleSet.hpp"

#include <array>
#include <fstream>
#include <memory>
#include <string>

namespace sph {

template <int D>
class FreeBody : public BodyMotion<D> {
public:
    //- From the motion dictionary and the body's set (its attributes hold the state of a
    //  restarted run); halvedAxis: the axis normal to a symmetry plane that cuts the body, -1
    //  (none) or -2 (two planes cut it: refused)
    FreeBody(const Dictionary& motion, const ParticleSet& body, const Vec<D>& gravity, int halvedAxis);
    ~FreeBody() override;

    Vec<D> velocity(Real t) const override;  // of the reference point, at the state's time
    Vec<D> acceleration(Real t) const override;  // of the reference point
    Vec<D> displacement(Real t0, Real t1) const override;  // of the reference point over the last advance
    bool turns() const override { return freeRotation_; }
    AxialVector<D> angularVelocity(Real) const override { return omega_; }
    AxialVector<D> angularAcceleration(Real) const override { return angularAccelerationAt(orientation(), omega_); }
    Rotation<D> turn(Real, Real) const override { return lastTurn_; }  // over the last advance

    //- The fluid's force and moment (about the centre of mass) on the body's particles in
    //  the case (half the body where a symmetry plane cuts it)
    void setFluidLoads(const Vec<D>& force, const AxialVector<D>& moment);
    //- Advance the body from t0 to t1 (the loads held)
    void advance(Real t0, Real t1);
    //- The centre of mass now
    Vec<D> centreOfMass() const { return c_; }
    //- The turn since generation now
    Rotation<D> orientation() const;
    //- Keep the state in the set's attributes (for the written time folders)
    void storeState(ParticleSet& body) const;
    //- Record into table (postProcessing/bodies/<startTime>/<body>.dat) from now on; writes its header
    void openRecord(TableFile table);
    //- Append the state at time t
    void record(Real t);

    //- The right-hand side of the equations of motion, y = (c, v, theta, omega) in 2D,
    //  (c, v, q_w, q_x, q_y, q_z, omega) in 3D
    void rates(double t, const double* y, double* dydt) const;
    static constexpr int turnSize = D == 3 ? 7 : 2;
    static constexpr int size = 2 * D + turnSize;

private:
    //- The fluid's force on the whole body (twice the half's along a cutting symmetry plane)
    Vec<D> wholeFluidForce() const;
    //- Its moment about the centre of mass (about the plane's normal twice the half's)
    AxialVector<D> wholeFluidMoment() const;
    //- The centre of mass's acceleration at c, v (zero along held axes), and the angular
    //  one at orientation R and angular velocity omega
    Vec<D> centreAcceleration(const Vec<D>& c, const Vec<D>& v) const;
    AxialVector<D> angularAccelerationAt(const Rotation<D>& R, const AxialVector<D>& omega) const;
    //- Read the inertia (2D: a number; 3D: [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Iyz, Ixz])
    void readInertia(const Dictionary& motion);
    //- The state as the integrator's vector, and back
    void pack(double* y) const;
    void unpack(const double* y);

    Real mass_ = 1, inertia_ = 0;  // inertia_: 2D
    Eigen::Matrix<Real, 3, 3> inertiaTensor_ = Eigen::Matrix<Real, 3, 3>::Identity(),
                              inverseInertia_ = inertiaTensor_;  // 3D, generated axes
    std::array<bool, D> freeAxis_{};
    bool freeRotation_ = false;
    int rotationAxis_ = -1;  // 3D: the one fixed axis turned about (rotationX/Y/Z), or -1 (all three, or none)
    Vec<D> gravity_ = Vec<D>::Zero(), external_ = Vec<D>::Zero();
    Vec<D> stiffness_ = Vec<D>::Zero(), anchor_ = Vec<D>::Zero(), damping_ = Vec<D>::Zero();
    int halvedAxis_ = -1;
    // the state now: centre of mass, velocity, orientation (theta_ 2D, q_ 3D), angular velocity
    Vec<D> c_ = Vec<D>::Zero(), v_ = Vec<D>::Zero();
    Real theta_ = 0;
    Eigen::Quaternion<Real> q_ = Eigen::Quaternion<Real>::Identity();
    AxialVector<D> omega_ = AxialVector<D>::Zero();
    Vec<D> generatedArm_ = Vec<D>::Zero();  // reference point - centre of mass, in the generated orientation
    // the reference point's move and the turn over the last advance
    Vec<D> lastDisplacement_ = Vec<D>::Zero();
    Rotation<D> lastTurn_ = Rotation<D>::Identity();
    Vec<D> fluidForce_ = Vec<D>::Zero();
    AxialVector<D> fluidMoment_ = AxialVector<D>::Zero();
    Real relativeTolerance_ = 1e-8;
    std::unique_ptr<ArkodeIntegrator> ode_;
    std::unique_ptr<TableFile> out_;
};

}  // namespace sph
