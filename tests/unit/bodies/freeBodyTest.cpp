// Free rigid bodies (FreeBody.hpp) without fluid, against closed forms: a spring and
// gravity integrated to ARKODE's tolerance; a force fed in per step (as the fluid's is)
// converging at the coupling's first order; free rotation; restart from the stored state.
#include "bodies/FreeBody.hpp"
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

ParticleSet bodySet(const Vec<2>& reference) {
    ParticleSet set = ParticleSet::withStandardFields("b", SetKind::body, 2, 1);
    set.setAttribute(attributes::referencePoint, {reference.x(), reference.y()});
    set.setAttribute(attributes::displacement, {0, 0});
    return set;
}

std::unique_ptr<FreeBody<2>> freeBody(const std::string& motion, const ParticleSet& set,
                                      const Vec<2>& g = Vec<2>(0, -9.81), int halvedAxis = -1) {
    const Dictionary d = Dictionary::parse("bodies:\n  - name: b\n    motion: {type: free, " + motion + "}\n", "bodies",
                                           "constant/bodies");
    return std::make_unique<FreeBody<2>>(d.list("bodies")[0].subDict("motion"), set, g, halvedAxis);
}

ParticleSet bodySet3(const Vec<3>& reference) {
    ParticleSet set = ParticleSet::withStandardFields("b", SetKind::body, 3, 1);
    set.setAttribute(attributes::referencePoint, {reference.x(), reference.y(), reference.z()});
    set.setAttribute(attributes::displacement, {0, 0, 0});
    return set;
}

std::unique_ptr<FreeBody<3>> freeBody3(const std::string& motion, const ParticleSet& set, int halvedAxis = -1) {
    const Dictionary d = Dictionary::parse("bodies:\n  - name: b\n    motion: {type: free, " + motion + "}\n", "bodies",
                                           "constant/bodies");
    return std::make_unique<FreeBody<3>>(d.list("bodies")[0].subDict("motion"), set, Vec<3>::Zero(), halvedAxis);
}

// Follows a point of a 3D body as the solver moves it: the reference point's displacement,
// then the turn about the moved reference point
struct FollowedPoint {
    Vec<3> reference, point;
    void move(const FreeBody<3>& body, Real t0, Real t1) {
        const Vec<3> d = body.displacement(t0, t1);
        reference += d, point += d;
        point = reference + body.turn(t0, t1) * (point - reference);
    }
};

}  // namespace

TEST(freeBody, springAndGravityFollowTheClosedForm) {
    // m = 2, k = m w^2 (w = 2 pi): c_y(t) = y_eq + (y0 - y_eq) cos(w t) + (v0 / w) sin(w t),
    // y_eq = anchor - m g / k; x held
    const ParticleSet set = bodySet(Vec<2>(0.1, 1.0));
    const Real m = 2, w = 2 * M_PI, k = m * w * w, g = 9.81;
    auto body =
        freeBody("mass: 2, centreOfMass: [0, 1], freeMotion: [y], velocity: [0, 0.5], spring: {stiffness: [0, " +
                     std::to_string(k) + "], anchor: [0, 1]}, relativeTolerance: 1.0e-10",
                 set);
    const Real yEq = 1 - m * g / k;
    const Real dt = 1e-3;
    Vec<2> reference(0.1, 1.0);
    for (int n = 0; n < 1500; ++n) {
        body->advance(n * dt, (n + 1) * dt);
        reference += body->displacement(n * dt, (n + 1) * dt);
    }
    const Real t = 1.5;
    const Real y = yEq + (1 - yEq) * std::cos(w * t) + 0.5 / w * std::sin(w * t);
    EXPECT_NEAR(body->centreOfMass().y(), y, 1e-8);
    EXPECT_NEAR(body->centreOfMass().x(), 0, 1e-15);  // held
    EXPECT_NEAR(body->velocity(t).y(), -(1 - yEq) * w * std::sin(w * t) + 0.5 * std::cos(w * t), 1e-7);
    EXPECT_NEAR(body->acceleration(t).y(), -k / m * (y - 1) - g, 1e-6);
    EXPECT_NEAR((reference - body->centreOfMass() - Vec<2>(0.1, 0)).norm(), 0,
                1e-12);  // the reference point moves with it
}

TEST(freeBody, forceGivenPerStepConvergesAtFirstOrder) {
    // the fluid's force enters held over each step, F(t_n) = F0 cos(W t_n): the velocity's
    // error against the exact v = v0 + F0 / (m W) sin(W t) falls as dt (first-order coupling)
    const ParticleSet set = bodySet(Vec<2>(0, 0));
    const Real m = 3, F0 = 30, W = 5, T = 1;
    std::vector<Real> errors;
    for (const Real dt : {1e-2, 5e-3, 2.5e-3}) {
        auto body = freeBody("mass: 3, centreOfMass: [0, 0], freeMotion: [x], velocity: [1, 0], gravity: false", set);
        const int steps = static_cast<int>(std::lround(T / dt));
        for (int n = 0; n < steps; ++n) {
            body->setFluidLoads(Vec<2>(F0 * std::cos(W * n * dt), 0), AxialVector<2>::Zero());
            body->advance(n * dt, (n + 1) * dt);
        }
        errors.push_back(std::fabs(body->velocity(T).x() - (1 + F0 / (m * W) * std::sin(W * T))));
    }
    EXPECT_NEAR(errors[0] / errors[1], 2.0, 0.1);
    EXPECT_NEAR(errors[1] / errors[2], 2.0, 0.1);
    EXPECT_LT(errors[2], 1e-2);
}

TEST(freeBody, turnsUnderAMomentAboutItsCentreOfMass) {
    // a constant moment M on inertia I: theta = M t^2 / (2 I); the reference point, 0.5 m from
    // the centre of mass, turns with it, and the solver's move (displacement of the reference
    // point, then the turn about it) is the rigid turn about the centre of mass
    ParticleSet set = bodySet(Vec<2>(1.5, 1.0));
    auto body =
        freeBody("mass: 10, centreOfMass: [1, 1], momentOfInertia: 2, freeMotion: [x, y, rotation], velocity: [0, 0]",
                 set, Vec<2>::Zero());
    ASSERT_TRUE(body->turns());
    const Real M = 4, I = 2, dt = 1e-3;
    Vec<2> reference(1.5, 1.0), particle(1.5, 1.2);  // a particle of the body, followed as the solver moves it
    Real angle = 0;
    for (int n = 0; n < 500; ++n) {
        body->setFluidLoads(Vec<2>::Zero(), AxialVector<2>(M));
        body->advance(n * dt, (n + 1) * dt);
        const Vec<2> d = body->displacement(n * dt, (n + 1) * dt);
        const Rotation<2> turn = body->turn(n * dt, (n + 1) * dt);
        reference += d, particle += d;
        particle = reference + turn * (particle - reference);
        angle += std::atan2(turn(1, 0), turn(0, 0));
    }
    const Real t = 0.5, theta = M * t * t / (2 * I);
    EXPECT_NEAR(angle, theta, 1e-9);
    EXPECT_NEAR(body->angularVelocity(t)[0], M / I * t, 1e-9);
    EXPECT_NEAR((body->centreOfMass() - Vec<2>(1, 1)).norm(), 0, 1e-12);  // no force: the centre stays
    const Vec<2> r0(0.5, 0.2);
    const Vec<2> expected = Vec<2>(1, 1) + Vec<2>(std::cos(theta) * r0.x() - std::sin(theta) * r0.y(),
                                                  std::sin(theta) * r0.x() + std::cos(theta) * r0.y());
    EXPECT_NEAR((particle - expected).norm(), 0, 1e-9);
    // the reference point's velocity is omega z x (reference - centre)
    const Vec<2> arm = reference - body->centreOfMass();
    EXPECT_NEAR((body->velocity(t) - M / I * t * Vec<2>(-arm.y(), arm.x())).norm(), 0, 1e-9);
}

TEST(freeBody, restartsFromTheStoredStateExactly) {
    // run 200 steps; or 100, store the state in the set's attributes, build a new body from them
    // (its dictionary's initial values then unused) and run 100 more: the same state to the bit
    const std::string motion =
        "mass: 2, centreOfMass: [0, 1], freeMotion: [y], velocity: [0, 0.5], spring: {stiffness: [0, 50], anchor: [0, 1]}";
    ParticleSet set = bodySet(Vec<2>(0, 1));
    auto whole = freeBody(motion, set);
    const Real dt = 1e-3;
    for (int n = 0; n < 200; ++n) {
        whole->setFluidLoads(Vec<2>(0, 3 * std::sin(n * dt)), AxialVector<2>::Zero());
        whole->advance(n * dt, (n + 1) * dt);
    }
    auto first = freeBody(motion, set);
    for (int n = 0; n < 100; ++n) {
        first->setFluidLoads(Vec<2>(0, 3 * std::sin(n * dt)), AxialVector<2>::Zero());
        first->advance(n * dt, (n + 1) * dt);
    }
    first->storeState(set);
    set.setAttribute(attributes::referencePoint, {0, first->centreOfMass().y()});
    auto second = freeBody(motion, set);
    for (int n = 100; n < 200; ++n) {
        second->setFluidLoads(Vec<2>(0, 3 * std::sin(n * dt)), AxialVector<2>::Zero());
        second->advance(n * dt, (n + 1) * dt);
    }
    EXPECT_EQ(second->centreOfMass().y(), whole->centreOfMass().y());
    EXPECT_EQ(second->velocity(0.2).y(), whole->velocity(0.2).y());
}

TEST(freeBody, refusesWhatItCannotDo) {
    const ParticleSet set = bodySet(Vec<2>(0, 0));
    auto message = [&](const std::string& motion, int halved = -1) {
        try {
            freeBody(motion, set, Vec<2>(0, -9.81), halved);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_THAT(message("mass: 1, centreOfMass: [0, 0], freeMotion: [y, spin], velocity: [0, 0]"),
                testing::HasSubstr("unknown degree of freedom 'spin'"));
    EXPECT_THAT(message("mass: 1, centreOfMass: [0, 0], freeMotion: [rotation], velocity: [0, 0]"),
                testing::HasSubstr("momentOfInertia"));
    EXPECT_THAT(message("mass: 1, centreOfMass: [0, 0], freeMotion: [y], velocity: [1, 0]"),
                testing::HasSubstr("held along x"));
    EXPECT_THAT(message("mass: 1, centreOfMass: [0, 0], freeMotion: [x, y], velocity: [0, 0]", 0),
                testing::HasSubstr("symmetry plane cuts body 'b'"));
    EXPECT_THAT(message("centreOfMass: [0, 0], freeMotion: [y], velocity: [0, 0]"), testing::HasSubstr("mass"));
}

TEST(freeBody3D, turnsUnderAMomentAboutAPrincipalAxis) {
    // from rest, a constant moment M along the principal axis y (I_yy = 3): angle M t^2 / (2 I)
    // about y, q = (cos(angle/2), 0, sin(angle/2), 0); a particle at r0 from the centre of
    // mass, moved as the solver moves it, sits at c + R_y(angle) r0
    const Vec<3> c(1, 2, 3), r0(0.3, -0.2, 0.5);
    const ParticleSet set = bodySet3(c + Vec<3>(0.1, 0, 0));
    auto body = freeBody3(
        "mass: 10, centreOfMass: [1, 2, 3], momentOfInertia: [2, 3, 4], freeMotion: [x, y, z, rotation], "
        "velocity: [0, 0, 0], relativeTolerance: 1.0e-10",
        set);
    ASSERT_TRUE(body->turns());
    const Real M = 1.5, I = 3, dt = 1e-3;
    FollowedPoint p{c + Vec<3>(0.1, 0, 0), c + r0};
    for (int n = 0; n < 800; ++n) {
        body->setFluidLoads(Vec<3>::Zero(), AxialVector<3>(0, M, 0));
        body->advance(n * dt, (n + 1) * dt);
        p.move(*body, n * dt, (n + 1) * dt);
    }
    const Real t = 0.8, angle = M * t * t / (2 * I);
    const Rotation<3> expected = Eigen::AngleAxis<Real>(angle, Vec<3>::UnitY()).toRotationMatrix();
    EXPECT_NEAR((body->orientation() - expected).norm(), 0, 1e-9);
    EXPECT_NEAR((body->angularVelocity(t) - AxialVector<3>(0, M / I * t, 0)).norm(), 0, 1e-9);
    EXPECT_NEAR((body->angularAcceleration(t) - AxialVector<3>(0, M / I, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((body->centreOfMass() - c).norm(), 0, 1e-12);
    EXPECT_NEAR((p.point - (c + expected * r0)).norm(), 0, 1e-9);
    // the reference point's velocity and acceleration: omega x r, alpha x r + omega x (omega x r)
    const Vec<3> arm = p.reference - c, w(0, M / I * t, 0), a(0, M / I, 0);
    EXPECT_NEAR((body->velocity(t) - w.cross(arm)).norm(), 0, 1e-9);
    EXPECT_NEAR((body->acceleration(t) - (a.cross(arm) + w.cross(w.cross(arm)))).norm(), 0, 1e-9);
}

TEST(freeBody3D, torqueFreeBodyKeepsItsAngularMomentumAndEnergy) {
    // an asymmetric body (principal moments 1, 2, 3, axes turned off x, y, z by the
    // products of inertia) spinning about no principal axis: Euler's equations keep the
    // angular momentum I_w omega (fixed axes) and the energy omega . I_w omega / 2, while omega
    // itself wanders (the check would pass trivially for a body spinning steadily)
    const ParticleSet set = bodySet3(Vec<3>(0, 0, 0));
    auto body = freeBody3(
        "mass: 1, centreOfMass: [0, 0, 0], momentOfInertia: [2, 2.5, 1.5, 0.3, -0.2, 0.1], "
        "freeMotion: [rotation], velocity: [0, 0, 0], angularVelocity: [200, 300, -150], "
        "relativeTolerance: 1.0e-10",
        set);
    Eigen::Matrix<Real, 3, 3> I;
    I << 2, 0.3, 0.1, 0.3, 2.5, -0.2, 0.1, -0.2, 1.5;
    auto momentum = [&](const FreeBody<3>& b) {
        const Rotation<3> R = b.orientation();
        return Vec<3>(R * I * R.transpose() * b.angularVelocity(0));
    };
    auto energy = [&](const FreeBody<3>& b) {
        const Rotation<3> R = b.orientation();
        const Vec<3> w = b.angularVelocity(0);
        return 0.5 * w.dot(R * I * R.transpose() * w);
    };
    const Vec<3> L0 = momentum(*body), w0 = body->angularVelocity(0);
    const Real E0 = energy(*body), dt = 1e-3;
    for (int n = 0; n < 2000; ++n) body->advance(n * dt, (n + 1) * dt);
    EXPECT_LT((momentum(*body) - L0).norm() / L0.norm(), 1e-7);
    EXPECT_LT(std::fabs(energy(*body) - E0) / E0, 1e-7);
    EXPECT_GT((body->angularVelocity(0) - w0).norm() / w0.norm(), 0.1);  // omega did change
    EXPECT_NEAR(Eigen::Quaternion<Real>(body->orientation()).norm(), 1, 1e-12);
}

TEST(freeBody3D, symmetricTopPrecessesAtTheClosedFormRate) {
    // torque-free symmetric body (I_xx = I_yy = 1, I_zz = 2) with omega = (1, 0, 4) rad/s:
    // its symmetry axis e_z turns about the angular momentum L at |L| / I_xx (Landau &
    // Lifshitz, Mechanics, section 33); e_z(t) = R(L, |L| t / I_xx) e_z
    const ParticleSet set = bodySet3(Vec<3>(0, 0, 0));
    const Real degree = M_PI / 180;
    auto body = freeBody3(
        "mass: 1, centreOfMass: [0, 0, 0], momentOfInertia: [1, 1, 2], freeMotion: [rotation], "
        "velocity: [0, 0, 0], angularVelocity: [" +
            std::to_string(1 / degree) + ", 0, " + std::to_string(4 / degree) + "], relativeTolerance: 1.0e-10",
        set);
    const Vec<3> L(1, 0, 8);
    const Real dt = 2e-3, T = 3;
    const int steps = static_cast<int>(std::lround(T / dt));
    for (int n = 0; n < steps; ++n) body->advance(n * dt, (n + 1) * dt);
    const Vec<3> axis = body->orientation() * Vec<3>::UnitZ();
    const Vec<3> expected = Eigen::AngleAxis<Real>(L.norm() * T, L.normalized()) * Vec<3>::UnitZ();
    EXPECT_LT((axis - expected).norm(), 1e-7);
    EXPECT_GT((axis - Vec<3>::UnitZ()).norm(), 0.1);  // it did precess
}

TEST(freeBody3D, restartsFromTheStoredStateExactly) {
    const std::string motion =
        "mass: 2, centreOfMass: [0, 0, 1], momentOfInertia: [1, 2, 3], freeMotion: [x, z, rotation], "
        "velocity: [0.5, 0, 0], angularVelocity: [30, -60, 90]";
    ParticleSet set = bodySet3(Vec<3>(0.2, 0.1, 1));
    auto loads = [](FreeBody<3>& b, int n) {
        b.setFluidLoads(Vec<3>(std::sin(n * 1e-3), 0, 1), AxialVector<3>(0.1, std::cos(n * 1e-3), 0));
    };
    const Real dt = 1e-3;
    auto whole = freeBody3(motion, set);
    FollowedPoint p{Vec<3>(0.2, 0.1, 1), Vec<3>(0.2, 0.1, 1)};
    for (int n = 0; n < 200; ++n) loads(*whole, n), whole->advance(n * dt, (n + 1) * dt);
    auto first = freeBody3(motion, set);
    for (int n = 0; n < 100; ++n)
        loads(*first, n), first->advance(n * dt, (n + 1) * dt), p.move(*first, n * dt, (n + 1) * dt);
    first->storeState(set);
    set.setAttribute(attributes::referencePoint, {p.reference.x(), p.reference.y(), p.reference.z()});
    auto second = freeBody3(motion, set);
    for (int n = 100; n < 200; ++n) loads(*second, n), second->advance(n * dt, (n + 1) * dt);
    for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(second->centreOfMass()[d], whole->centreOfMass()[d]);
        EXPECT_EQ(second->angularVelocity(0)[d], whole->angularVelocity(0)[d]);
    }
    EXPECT_EQ(second->orientation(), whole->orientation());
    EXPECT_EQ(second->centreOfMass().y(), 0);  // held along y
}

TEST(freeBody3D, pitchesAboutOneFixedAxis) {
    // free only about y (rotationY, a hull section pitching), a moment with parts on every
    // axis and an inertia tensor with products: it turns about y alone, theta = M_y t^2 /
    // (2 I_yy) (the bearings take the rest); where a symmetry plane y = const halves the
    // body, the half's moment about y counts twice
    const ParticleSet set = bodySet3(Vec<3>(0.5, 0, 0));
    const std::string motion =
        "mass: 10, centreOfMass: [0, 0, 0], momentOfInertia: [2, 3, 4, 0.2, -0.3, 0.1], "
        "freeMotion: [x, z, rotationY], velocity: [0, 0, 0], relativeTolerance: 1.0e-10";
    for (const int halved : {-1, 1}) {
        auto body = freeBody3(motion, set, halved);
        const Real My = 1.5, Iyy = 3, dt = 1e-3, t = 0.6;
        for (int n = 0; n < 600; ++n) {
            body->setFluidLoads(Vec<3>::Zero(), AxialVector<3>(0.3, My, -0.7));
            body->advance(n * dt, (n + 1) * dt);
        }
        const Real whole = halved < 0 ? My : 2 * My;
        const Rotation<3> expected =
            Eigen::AngleAxis<Real>(whole * t * t / (2 * Iyy), Vec<3>::UnitY()).toRotationMatrix();
        EXPECT_NEAR((body->orientation() - expected).norm(), 0, 1e-9) << "halved " << halved;
        EXPECT_NEAR((body->angularVelocity(t) - AxialVector<3>(0, whole / Iyy * t, 0)).norm(), 0, 1e-9);
    }
}

TEST(freeBody3D, refusesWhatItCannotDo) {
    const ParticleSet set = bodySet3(Vec<3>(0, 0, 0));
    auto message = [&](const std::string& motion) {
        try {
            freeBody3("mass: 1, centreOfMass: [0, 0, 0], velocity: [0, 0, 0], " + motion, set);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_THAT(message("freeMotion: [rotation], momentOfInertia: 2"), testing::HasSubstr("inertia tensor in 3D"));
    EXPECT_THAT(message("freeMotion: [rotation], momentOfInertia: [1, 2]"), testing::HasSubstr("expected 3 values"));
    EXPECT_THAT(message("freeMotion: [rotation], momentOfInertia: [1, 1, 3]"),
                testing::HasSubstr("not the inertia tensor of a rigid body"));
    EXPECT_THAT(message("freeMotion: [rotation], momentOfInertia: [1, 1, 1, 2, 0, 0]"),
                testing::HasSubstr("not the inertia tensor"));
    EXPECT_THAT(message("freeMotion: [rotation], momentOfInertia: [1, 1, 1], angularVelocity: 5"),
                testing::HasSubstr("expected a vector [x, y, z] in 3D"));
    EXPECT_THAT(message("freeMotion: [z], angularVelocity: [0, 0, 5]"), testing::HasSubstr("held from turning"));
    EXPECT_EQ(message("freeMotion: [rotation], momentOfInertia: [1, 2, 3], angularVelocity: [0, 0, 5]"), "no error");
    EXPECT_THAT(message("freeMotion: [rotationX, rotationY], momentOfInertia: [1, 2, 3]"),
                testing::HasSubstr("one fixed axis"));
    EXPECT_THAT(message("freeMotion: [rotation, rotationZ], momentOfInertia: [1, 2, 3]"),
                testing::HasSubstr("exclude each other"));
    EXPECT_THAT(message("freeMotion: [rotationZ], momentOfInertia: [1, 2, 3], angularVelocity: [1, 0, 5]"),
                testing::HasSubstr("turns about z only"));
    EXPECT_THAT(message("freeMotion: [x, rotationW], momentOfInertia: [1, 2, 3]"),
                testing::HasSubstr("rotationX, rotationY"));
    const auto halved = [&](const std::string& motion) {
        try {
            freeBody3("mass: 1, centreOfMass: [0, 0, 0], velocity: [0, 0, 0], " + motion, set, 1);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_THAT(halved("freeMotion: [rotationX], momentOfInertia: [1, 2, 3]"),
                testing::HasSubstr("only about the plane's normal"));
    EXPECT_THAT(halved("freeMotion: [rotation], momentOfInertia: [1, 2, 3]"),
                testing::HasSubstr("only about the plane's normal"));
    EXPECT_EQ(halved("freeMotion: [x, z, rotationY], momentOfInertia: [1, 2, 3]"), "no error");
}
