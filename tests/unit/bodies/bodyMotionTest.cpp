// Prescribed body motions against their closed forms
#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

std::unique_ptr<BodyMotion<2>> motionOf(const std::string& motion) {
    const Dictionary d =
        Dictionary::parse("bodies:\n  - name: b\n    motion: " + motion + "\n", "bodies", "constant/bodies");
    return makeBodyMotion<2>(d.list("bodies")[0].subDict("motion"));
}

std::unique_ptr<BodyMotion<3>> motionOf3(const std::string& motion) {
    const Dictionary d =
        Dictionary::parse("bodies:\n  - name: b\n    motion: " + motion + "\n", "bodies", "constant/bodies");
    return makeBodyMotion<3>(d.list("bodies")[0].subDict("motion"));
}

}  // namespace

TEST(bodyMotion, sinusoidalIsExact) {
    const auto m = motionOf("{type: sinusoidal, amplitude: [0, 0.1], frequency: 2, phase: 30}");
    const double w = 4 * M_PI, phi = M_PI / 6;
    // summed over many small steps the displacement is A (sin(w t + phi) - sin phi)
    Vec<2> d = Vec<2>::Zero();
    const double dt = 1e-3;
    for (int k = 0; k < 700; ++k) d += m->displacement(k * dt, (k + 1) * dt);
    EXPECT_NEAR(d.y(), 0.1 * (std::sin(w * 0.7 + phi) - std::sin(phi)), 1e-12);
    EXPECT_NEAR(d.x(), 0.0, 1e-15);
    EXPECT_NEAR(m->velocity(0.3).y(), 0.1 * w * std::cos(w * 0.3 + phi), 1e-12);
    EXPECT_NEAR(m->acceleration(0.3).y(), -0.1 * w * w * std::sin(w * 0.3 + phi), 1e-9);
}

TEST(bodyMotion, velocityTableInterpolatesAndHolds) {
    const auto m = motionOf("{type: velocityTable, times: [0.1, 0.3], velocities: [[0, -5], [0, -3]]}");
    EXPECT_NEAR(m->velocity(0.0).y(), -5, 1e-12);  // before the first row
    EXPECT_NEAR(m->velocity(0.2).y(), -4, 1e-12);  // halfway
    EXPECT_NEAR(m->velocity(0.5).y(), -3, 1e-12);  // after the last
    EXPECT_NEAR(m->acceleration(0.2).y(), 10, 1e-9);
    EXPECT_NEAR(m->acceleration(0.5).y(), 0, 1e-12);
    // displacement from 0 to 0.4: -5 * 0.1 - 4 * 0.2 - 3 * 0.1 = -1.6 (steps that straddle no row are exact)
    Vec<2> d = Vec<2>::Zero();
    for (int k = 0; k < 400; ++k) d += m->displacement(k * 1e-3, (k + 1) * 1e-3);
    EXPECT_NEAR(d.y(), -1.6, 1e-9);
}

TEST(bodyMotion, surfaceVelocitySlidesInPlace) {
    const auto m = motionOf("{type: surfaceVelocity, velocity: [1, 0]}");
    EXPECT_EQ(m->displacement(0, 1).norm(), 0.0);
    EXPECT_EQ(m->velocity(3).x(), 1.0);
    EXPECT_FALSE(m->translates());
    const auto part = motionOf("{type: surfaceVelocity, velocity: [1, 0], slidingPart: {min: [0, 0], max: [1, 2]}}");
    EXPECT_EQ(part->velocityAt(Vec<2>(0.5, 1.01), 0).x(), 1.0);  // between the walls
    EXPECT_EQ(part->velocityAt(Vec<2>(1.02, 1.01), 0).x(), 0.0);  // over a side wall: at rest
}

TEST(bodyMotion, rotationsAreExact) {
    const auto m = motionOf(
        "{type: constantVelocity, velocity: [0, 0], rotation: {type: sinusoidal, amplitude: 10, "
        "frequency: 0.5, phase: 90}}");
    ASSERT_TRUE(m->rotation);
    const double A = 10 * M_PI / 180, w = M_PI, phi = M_PI / 2;
    double angle = 0;
    for (int k = 0; k < 300; ++k) angle += m->rotation->angle(k * 1e-3, (k + 1) * 1e-3);
    EXPECT_NEAR(angle, A * (std::sin(w * 0.3 + phi) - std::sin(phi)), 1e-12);
    EXPECT_NEAR(m->rotation->rate(0.3), A * w * std::cos(w * 0.3 + phi), 1e-12);
    EXPECT_NEAR(m->rotation->acceleration(0.3), -A * w * w * std::sin(w * 0.3 + phi), 1e-12);
    const auto c =
        motionOf("{type: velocityTable, times: [0], velocities: [[0, -1]], rotation: {type: constantRate, rate: 45}}");
    EXPECT_NEAR(c->rotation->angle(0, 2), M_PI / 2, 1e-15);
    EXPECT_FALSE(motionOf("{type: constantVelocity, velocity: [0, -5]}")->rotation);
}

TEST(bodyMotion, constantAndFixed) {
    EXPECT_NEAR(motionOf("{type: constantVelocity, velocity: [1, -5]}")->displacement(0.2, 0.5).y(), -1.5, 1e-12);
    EXPECT_EQ(motionOf("{type: fixed}"), nullptr);
}

TEST(bodyMotion, badTablesAreErrors) {
    auto errorOf = [](const std::string& motion) {
        try {
            motionOf(motion);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_THAT(errorOf("{type: velocityTable, times: [0, 0.1], velocities: [[0, -5]]}"),
                testing::HasSubstr(
                    "constant/bodies:3: 'bodies[0].motion.velocities': expected one velocity per time (2), found 1"));
    EXPECT_THAT(errorOf("{type: velocityTable, times: [0.2, 0.1], velocities: [[0, -5], [0, -4]]}"),
                testing::HasSubstr("constant/bodies:3: 'bodies[0].motion.times': the times must increase"));
}

TEST(bodyMotion, turnsAboutAnAxisIn3D) {
    // 30 deg/s about (1, 1, 0) / sqrt 2 for 2 s: the turns of the steps compose to the
    // rotation by 60 deg about that axis; omega = rate * axis, alpha = 0
    const auto m = motionOf3(
        "{type: constantVelocity, velocity: [0, 0, -1], rotation: {type: constantRate, rate: 30, axis: [2, 2, 0]}}");
    ASSERT_TRUE(m->turns());
    const Vec<3> axis = Vec<3>(1, 1, 0).normalized();
    Rotation<3> R = Rotation<3>::Identity();
    for (int k = 0; k < 200; ++k) R = m->turn(k * 1e-2, (k + 1) * 1e-2) * R;
    EXPECT_NEAR((R - Eigen::AngleAxis<Real>(M_PI / 3, axis).toRotationMatrix()).norm(), 0, 1e-13);
    EXPECT_NEAR((m->angularVelocity(1.0) - M_PI / 6 * axis).norm(), 0, 1e-15);
    EXPECT_NEAR(m->angularAcceleration(1.0).norm(), 0, 1e-15);
    // sinusoidal: alpha = -A w^2 sin(w t + phi) along the axis
    const auto s = motionOf3(
        "{type: constantVelocity, velocity: [0, 0, 0], rotation: {type: sinusoidal, axis: [0, 0, 3], "
        "amplitude: 10, frequency: 0.5}}");
    const double A = 10 * M_PI / 180, w = M_PI;
    EXPECT_NEAR((s->angularAcceleration(0.3) - Vec<3>(0, 0, -A * w * w * std::sin(w * 0.3))).norm(), 0, 1e-12);
    auto message = [](const std::string& motion, bool three) {
        try {
            if (three)
                motionOf3(motion);
            else
                motionOf(motion);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_THAT(
        message("{type: constantVelocity, velocity: [0, 0, 0], rotation: {type: constantRate, rate: 30}}", true),
        testing::HasSubstr("turns about an axis"));
    EXPECT_THAT(
        message(
            "{type: constantVelocity, velocity: [0, 0, 0], rotation: {type: constantRate, rate: 30, axis: [0, 0, 0]}}",
            true),
        testing::HasSubstr("non-zero"));
    EXPECT_THAT(
        message("{type: constantVelocity, velocity: [0, 0], rotation: {type: constantRate, rate: 30, axis: [0, 0, 1]}}",
                false),
        testing::HasSubstr("2D bodies turn about z"));
}
