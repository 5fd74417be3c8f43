#include "bodies/FreeBody.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sph {

namespace {

template <int D>
Vec<D> attribute(const ParticleSet& set, const AttributeName& a) {
    return set.vectorAttribute<D>(a);
}

template <int D>
AxialVector<D> axialAttribute(const ParticleSet& set, const AttributeName& a) {
    const std::vector<Real>& values = set.attribute(a);  // its length checked where it was set
    AxialVector<D> v = AxialVector<D>::Zero();
    for (int d = 0; d < v.size() && d < static_cast<int>(values.size()); ++d) v[d] = values[d];
    return v;
}

template <class V>
std::vector<Real> values(const V& v) {
    return std::vector<Real>(v.data(), v.data() + v.size());
}

}  // namespace

template <int D>
FreeBody<D>::FreeBody(const Dictionary& motion, const ParticleSet& body, const Vec<D>& gravity, int halvedAxis)
    : halvedAxis_(halvedAxis) {
    mass_ = motion.scalar("mass");
    const char* axisNames[] = {"x", "y", "z"};
    const std::vector<std::string> dofs = motion.wordList("freeMotion");
    for (const std::string& dof : dofs) {
        bool known = false;
        for (int d = 0; d < D; ++d)
            if (dof == axisNames[d]) freeAxis_[d] = known = true;
        if (dof == "rotation") {
            if (D == 1) motion.error("freeMotion", "a 1D body cannot turn");
            freeRotation_ = known = true;
        }
        for (int d = 0; D == 3 && d < 3; ++d)
            if (dof == std::string("rotation") + "XYZ"[d]) {
                if (rotationAxis_ >= 0)
                    motion.error("freeMotion", "a 3D body turns about one fixed axis or freely about all three");
                rotationAxis_ = d, freeRotation_ = known = true;
            }
        if (!known)
            motion.error("freeMotion", "unknown degree of freedom '" + dof + "' (expected " +
                                           (D == 1   ? "x"
                                            : D == 2 ? "x, y or rotation"
                                                     : "x, y, z, rotation, or one of rotationX, rotationY, rotationZ") +
                                           ")");
    }
    if (rotationAxis_ >= 0 && std::count(dofs.begin(), dofs.end(), "rotation"))
        motion.error("freeMotion", "rotation (about all three axes) and " + std::string("rotation") +
                                       "XYZ"[rotationAxis_] + " (about one) exclude each other");
    if (freeRotation_) readInertia(motion);
    if (halvedAxis_ == -2)
        motion.error("type", "body '" + body.name() +
                                 "' is cut by two symmetry planes (the case holds a quarter of it): a free body "
                                 "may be cut by one plane only");
    if (halvedAxis_ >= 0) {
        if (freeAxis_[halvedAxis_])
            motion.error("freeMotion", std::string("the symmetry plane cuts body '") + body.name() +
                                           "': it cannot move across it (" + axisNames[halvedAxis_] + ")");
        if (freeRotation_ && rotationAxis_ != halvedAxis_)
            motion.error("freeMotion", std::string("the symmetry plane cuts body '") + body.name() +
                                           "': it can turn only about the "
                                           "plane's normal (3D: rotation" +
                                           "XYZ"[halvedAxis_] + ")");
    }
    if (motion.boolean("gravity")) gravity_ = gravity;
    if (motion.has("externalForce")) external_ = motion.vector<D>("externalForce");
    if (motion.has("spring")) {
        const Dictionary spring = motion.subDict("spring");
        stiffness_ = spring.vector<D>("stiffness");
        anchor_ = spring.vector<D>("anchor");
        if (spring.has("damping")) damping_ = spring.vector<D>("damping");
    }
    relativeTolerance_ = motion.scalar("relativeTolerance");

    if (!body.has(attributes::referencePoint))
        motion.error("type", "body '" + body.name() + "' has no referencePoint: regenerate the case with sphGenerate");
    if (body.has(
            attributes::orientation)) {  // turned since generation (a restarted run; its length checked where read)
        const std::vector<Real>& o = body.attribute(attributes::orientation);
        if constexpr (D == 3)
            q_ = Eigen::Quaternion<Real>(o[0], o[1], o[2], o[3]).normalized();
        else
            theta_ = o[0];
    }
    const Vec<D> reference = attribute<D>(body, attributes::referencePoint);
    if (body.has(attributes::centreOfMass)) {  // a restarted run: the state the last one wrote
        c_ = attribute<D>(body, attributes::centreOfMass);
        v_ = attribute<D>(body, attributes::bodyVelocity);
        omega_ = axialAttribute<D>(body, attributes::angularVelocity);
        fluidForce_ = attribute<D>(body, attributes::fluidForce);
        fluidMoment_ = axialAttribute<D>(body, attributes::fluidMoment);
    } else {
        c_ = motion.vector<D>("centreOfMass");
        if (body.has(attributes::displacement)) c_ += attribute<D>(body, attributes::displacement);
        v_ = motion.vector<D>("velocity");
        for (int d = 0; d < D; ++d)
            if (!freeAxis_[d] && v_[d] != 0)
                motion.error("velocity", std::string("the body is held along ") + axisNames[d] +
                                             " (freeMotion): its velocity there must be 0");
        const Real degree = M_PI / 180;
        if (D == 3 && motion.isList("angularVelocity")) {
            omega_ = motion.vector < D == 3 ? 3 : 1 > ("angularVelocity") * degree;
        } else if (motion.isList("angularVelocity")) {
            motion.error("angularVelocity", "expected a number (the rate about z) in 2D");
        } else {
            const Real rate = motion.scalar("angularVelocity");
            if (D == 3 && rate != 0) motion.error("angularVelocity", "expected a vector [x, y, z] in 3D");
            omega_ = AxialVector<D>::Constant(D == 3 ? 0 : rate * degree);
        }
        if (!freeRotation_ && omega_.norm() != 0)
            motion.error("angularVelocity", "the body is held from turning (freeMotion): expected 0");
        if constexpr (D == 3)
            if (rotationAxis_ >= 0 &&
                (omega_ - omega_[rotationAxis_] * AxialVector<D>::Unit(rotationAxis_)).norm() != 0)
                motion.error("angularVelocity", std::string("the body turns about ") + "xyz"[rotationAxis_] +
                                                    " only (freeMotion): the other components must be 0");
    }
    // reference point - centre of mass as generated: kept by a restarted run (recomputing it
    // from the turned state would differ by round-off, and the restart would not be exact)
    if (body.has(attributes::generatedArm))
        generatedArm_ = attribute<D>(body, attributes::generatedArm);
    else
        generatedArm_ = orientation().transpose() * (reference - c_);
}

template <int D>
FreeBody<D>::~FreeBody() = default;

template <int D>
void FreeBody<D>::readInertia(const Dictionary& motion) {
    if (!motion.has("momentOfInertia"))
        motion.error("momentOfInertia", "a body free to turn needs its moment of inertia");
    if constexpr (D == 3) {
        if (!motion.isList("momentOfInertia"))
            motion.error("momentOfInertia",
                         "expected the inertia tensor in 3D: [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]");
        const std::vector<Real> I = motion.scalarList("momentOfInertia");
        if (I.size() != 3 && I.size() != 6)
            motion.error("momentOfInertia",
                         "expected 3 values [Ixx, Iyy, Izz] or 6 [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], found " +
                             std::to_string(I.size()));
        inertiaTensor_.setZero();
        for (int d = 0; d < 3; ++d) inertiaTensor_(d, d) = I[d];
        if (I.size() == 6) {
            inertiaTensor_(0, 1) = inertiaTensor_(1, 0) = I[3];
            inertiaTensor_(1, 2) = inertiaTensor_(2, 1) = I[4];
            inertiaTensor_(0, 2) = inertiaTensor_(2, 0) = I[5];
        }
        // a rigid body's tensor is positive definite and its principal moments obey the
        // triangle inequality (I1 + I2 >= I3)
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Real, 3, 3>> principal(inertiaTensor_);
        const auto p = principal.eigenvalues();  // ascending
        if (p[0] <= 0 || p[0] + p[1] < p[2] * (1 - 1e-6))
            motion.error("momentOfInertia",
                         "not the inertia tensor of a rigid body: principal moments " + std::to_string(p[0]) + ", " +
                             std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                             " (expected all positive, the two smaller adding up to the largest or more)");
        inverseInertia_ = inertiaTensor_.inverse();
    } else {
        if (motion.isList("momentOfInertia")) motion.error("momentOfInertia", "expected a number (about z) in 2D");
        inertia_ = motion.scalar("momentOfInertia");
        if (!(inertia_ > 0)) motion.error("momentOfInertia", "expected a positive moment of inertia");
    }
}

template <int D>
Rotation<D> FreeBody<D>::orientation() const {
    if constexpr (D == 3)
        return q_.toRotationMatrix();
    else if constexpr (D == 2)
        return planeRotation(theta_);
    else
        return Rotation<D>::Identity();
}

template <int D>
Vec<D> FreeBody<D>::wholeFluidForce() const {
    Vec<D> fluid = fluidForce_;
    if (halvedAxis_ >= 0) {  // the case holds half the body: the other half's force mirrors it
        fluid *= 2;
        fluid[halvedAxis_] = 0;
    }
    return fluid;
}

template <int D>
AxialVector<D> FreeBody<D>::wholeFluidMoment() const {
    if (halvedAxis_ < 0) return fluidMoment_;
    // the half's moment about the plane's normal doubles, the other components cancel
    AxialVector<D> whole = AxialVector<D>::Zero();
    if constexpr (D == 3) whole[halvedAxis_] = 2 * fluidMoment_[halvedAxis_];
    return whole;
}

template <int D>
Vec<D> FreeBody<D>::centreAcceleration(const Vec<D>& c, const Vec<D>& v) const {
    Vec<D> a = (wholeFluidForce() + mass_ * gravity_ + external_ - stiffness_.cwiseProduct(c - anchor_) -
                damping_.cwiseProduct(v)) /
               mass_;
    for (int d = 0; d < D; ++d)
        if (!freeAxis_[d]) a[d] = 0;
    return a;
}

template <int D>
AxialVector<D> FreeBody<D>::angularAccelerationAt(const Rotation<D>& R, const AxialVector<D>& omega) const {
    if (!freeRotation_) return AxialVector<D>::Zero();
    if constexpr (D == 3) {
        // Euler's equations in the fixed axes: I_w alpha = M - omega x (I_w omega), I_w = R I R^T;
        // about one fixed axis e only (the bearings take the rest): (e . I_w e) alpha = M . e,
        // omega x (I_w omega) having no part along e when omega is along it
        const Eigen::Matrix<Real, 3, 3> Iw = R * inertiaTensor_ * R.transpose();
        if (rotationAxis_ >= 0)
            return AxialVector<D>::Unit(rotationAxis_) *
                   (wholeFluidMoment()[rotationAxis_] / Iw(rotationAxis_, rotationAxis_));
        return R * inverseInertia_ * R.transpose() * (wholeFluidMoment() - omega.cross(Iw * omega));
    } else {
        (void)R, (void)omega;
        return wholeFluidMoment() / inertia_;
    }
}

template <int D>
void FreeBody<D>::rates(double, const double* y, double* dydt) const {
    using Map = Eigen::Map<const Eigen::Matrix<double, D, 1>>;
    const Vec<D> c = Map(y).template cast<Real>(), v = Map(y + D).template cast<Real>();
    const Vec<D> a = centreAcceleration(c, v);
    for (int d = 0; d < D; ++d) {
        dydt[d] = freeAxis_[d] ? v[d] : 0;
        dydt[D + d] = a[d];
    }
    double* turnRate = dydt + 2 * D;
    const double* turn = y + 2 * D;
    if constexpr (D == 3) {
        // dq/dt = (0, omega) q / 2 (omega in the fixed axes); domega/dt from Euler's equations
        const Eigen::Quaternion<Real> q(static_cast<Real>(turn[0]), static_cast<Real>(turn[1]),
                                        static_cast<Real>(turn[2]), static_cast<Real>(turn[3]));
        const AxialVector<D> omega(static_cast<Real>(turn[4]), static_cast<Real>(turn[5]), static_cast<Real>(turn[6]));
        const Eigen::Quaternion<Real> qDot = Eigen::Quaternion<Real>(0, omega.x(), omega.y(), omega.z()) * q;
        const AxialVector<D> alpha = angularAccelerationAt(q.normalized().toRotationMatrix(), omega);
        const Real halfRate[4] = {qDot.w() / 2, qDot.x() / 2, qDot.y() / 2, qDot.z() / 2};
        for (int k = 0; k < 4; ++k) turnRate[k] = freeRotation_ ? halfRate[k] : 0;
        for (int k = 0; k < 3; ++k) turnRate[4 + k] = alpha[k];
    } else {
        // 2D: alpha = M / I, whatever the angle and rate
        turnRate[0] = freeRotation_ ? turn[1] : 0;
        turnRate[1] =
            angularAccelerationAt(Rotation<D>::Identity(), AxialVector<D>::Constant(static_cast<Real>(turn[1])))[0];
    }
}

template <int D>
void FreeBody<D>::pack(double* y) const {
    for (int d = 0; d < D; ++d) y[d] = c_[d], y[D + d] = v_[d];
    double* turn = y + 2 * D;
    if constexpr (D == 3) {
        turn[0] = q_.w(), turn[1] = q_.x(), turn[2] = q_.y(), turn[3] = q_.z();
        for (int k = 0; k < 3; ++k) turn[4 + k] = omega_[k];
    } else {
        turn[0] = theta_, turn[1] = omega_[0];
    }
}

template <int D>
void FreeBody<D>::unpack(const double* y) {
    for (int d = 0; d < D; ++d) c_[d] = static_cast<Real>(y[d]), v_[d] = static_cast<Real>(y[D + d]);
    const double* turn = y + 2 * D;
    if constexpr (D == 3) {
        q_ = Eigen::Quaternion<Real>(static_cast<Real>(turn[0]), static_cast<Real>(turn[1]), static_cast<Real>(turn[2]),
                                     static_cast<Real>(turn[3]))
                 .normalized();
        for (int k = 0; k < 3; ++k) omega_[k] = static_cast<Real>(turn[4 + k]);
    } else {
        theta_ = static_cast<Real>(turn[0]), omega_[0] = static_cast<Real>(turn[1]);
    }
}

template <int D>
void FreeBody<D>::setFluidLoads(const Vec<D>& force, const AxialVector<D>& moment) {
    fluidForce_ = force;
    fluidMoment_ = moment;
}

template <int D>
void FreeBody<D>::advance(Real t0, Real t1) {
    // the integrator starts afresh every step, from the state alone: a run restarted from a
    // written state then takes exactly the steps the uninterrupted run takes
    double y[size];
    pack(y);
    if (ode_) {
        ode_->restart(t0, y);
    } else {
        const std::vector<double> absolute(size, 1e-12);
        ode_ = std::make_unique<ArkodeIntegrator>(
            size, y, absolute.data(), relativeTolerance_, t0,
            [this](double t, const double* state, double* rate) { rates(t, state, rate); });
    }
    const Vec<D> c0 = c_;
    const Rotation<D> R0 = orientation();
    const Vec<D> arm0 = R0 * generatedArm_;
    [[maybe_unused]] const Real theta0 = theta_;  // 2D: the turn as the angle's change
    ode_->advanceTo(t1);
    unpack(ode_->state());
    if constexpr (D == 2)
        lastTurn_ = planeRotation(theta_ - theta0);
    else
        lastTurn_ = orientation() * R0.transpose();
    // the reference point's move, from c0 + arm0 to c + turn arm0; the solver then turns
    // the particles about the moved reference point by the same turn, which together is the
    // rigid motion about the centre of mass
    lastDisplacement_ = (c_ - c0) - arm0 + lastTurn_ * arm0;
}

template <int D>
Vec<D> FreeBody<D>::velocity(Real) const {
    return v_ + cross<D>(omega_, orientation() * generatedArm_);
}

template <int D>
Vec<D> FreeBody<D>::acceleration(Real) const {
    const Vec<D> a = centreAcceleration(c_, v_);
    if (!freeRotation_) return a;
    const Rotation<D> R = orientation();
    return a + turningAcceleration<D>(omega_, angularAccelerationAt(R, omega_), R * generatedArm_);
}

template <int D>
Vec<D> FreeBody<D>::displacement(Real, Real) const {
    return lastDisplacement_;
}

template <int D>
void FreeBody<D>::storeState(ParticleSet& body) const {
    body.setAttribute(attributes::centreOfMass, values(c_));
    body.setAttribute(attributes::bodyVelocity, values(v_));
    body.setAttribute(attributes::angularVelocity, values(omega_));
    body.setAttribute(attributes::fluidForce, values(fluidForce_));
    body.setAttribute(attributes::fluidMoment, values(fluidMoment_));
    body.setAttribute(attributes::generatedArm, values(generatedArm_));
    if (freeRotation_) {  // the integrator's orientation (the particles' sum of turns differs by round-off)
        if constexpr (D == 3)
            body.setAttribute(attributes::orientation, {q_.w(), q_.x(), q_.y(), q_.z()});
        else if constexpr (D == 2)
            body.setAttribute(attributes::orientation, {theta_});
    }
}

template <int D>
void FreeBody<D>::openRecord(TableFile table) {
    out_ = std::make_unique<TableFile>(std::move(table));
    out_->precision(12);
    const char* axis[] = {"x", "y", "z"};
    if (D == 3)
        *out_
            << "# Free body: centre of mass c, velocity v, acceleration a, fluid force F, orientation q (unit quaternion"
               " w x y z, turned since generation), angular velocity omega [rad/s], angular acceleration alpha,"
               " fluid moment M about c (on the whole body)\n# Time";
    else
        *out_ << "# Free body: centre of mass c, angle theta [rad], velocity v, rate omega [rad/s], acceleration a,"
                 " angular acceleration alpha, fluid force F and moment M about c (on the whole body)\n# Time";
    for (const char* q : {"c", "v", "a", "F"})
        for (int d = 0; d < D; ++d) *out_ << ' ' << q << '_' << axis[d];
    if (D == 2) *out_ << " theta omega alpha M";
    if (D == 3) {
        *out_ << " q_w q_x q_y q_z";
        for (const char* q : {"omega", "alpha", "M"})
            for (int d = 0; d < 3; ++d) *out_ << ' ' << q << '_' << axis[d];
    }
    *out_ << '\n';
}

template <int D>
void FreeBody<D>::record(Real t) {
    if (!out_) return;
    const Vec<D> a = centreAcceleration(c_, v_), F = wholeFluidForce();
    const AxialVector<D> alpha = angularAccelerationAt(orientation(), omega_);
    const AxialVector<D> M = wholeFluidMoment();
    *out_ << t;
    for (const Vec<D>* q : std::initializer_list<const Vec<D>*>{&c_, &v_, &a, &F})
        for (int d = 0; d < D; ++d) *out_ << ' ' << (*q)[d];
    if (D == 2) *out_ << ' ' << theta_ << ' ' << omega_[0] << ' ' << alpha[0] << ' ' << M[0];
    if (D == 3) {
        *out_ << ' ' << q_.w() << ' ' << q_.x() << ' ' << q_.y() << ' ' << q_.z();
        for (const AxialVector<D>* q : std::initializer_list<const AxialVector<D>*>{&omega_, &alpha, &M})
            for (int d = 0; d < q->size(); ++d) *out_ << ' ' << (*q)[d];
    }
    *out_ << '\n';
    out_->flush();
}

template class FreeBody<1>;
template class FreeBody<2>;
template class FreeBody<3>;

namespace {
//- `free` in the body motions' selection table, for each dimension
template <int D>
struct AddFreeBody {
    AddFreeBody() {
        typename BodyMotionSelector<D>::Register(
            "free", [](const Dictionary& motion, const BodyMotionContext<D>& c) -> std::unique_ptr<BodyMotion<D>> {
                if (!c.body) motion.error("type", "a free body is made by the solver, with its particles");
                return std::make_unique<FreeBody<D>>(motion, *c.body, c.gravity, c.halvedAxis);
            });
    }
};
const AddFreeBody<1> free1;
const AddFreeBody<2> free2;
const AddFreeBody<3> free3;
}  // namespace

}  // namespace sph
