// How sphSlamLoads sees a body enter the water (EntryKinematics): first contact and depth for
// constant velocity (exact), a velocity table (the trapezoidal integral of the table), a free
// body's record (its centre of mass's descent, dV/dt its speed's slope), and the motions it
// refuses (sideways, turning, not reaching the surface).

#include "../TempCase.hpp"
#include "core/Error.hpp"
#include "postProcessing/EntryKinematics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace sph;
using testing::HasSubstr;

namespace {

std::string errorOf(const test::TempCase& c, Real gap) {
    try {
        EntryKinematics::read(c.get(), "wedge", gap, 0.1, false);
    } catch (const Error& e) { return e.what(); }
    return "no error";
}

std::string bodies(const std::string& motion) { return "bodies:\n  - name: wedge\n    motion: " + motion + "\n"; }

}  // namespace

TEST(entryKinematics, constantVelocityFirstContactAndDepthAreExact) {
    const test::TempCase c({{"constant/bodies", bodies("{type: constantVelocity, velocity: [0, -4]}")}});
    const EntryKinematics e = EntryKinematics::read(c.get(), "wedge", 0.02, 0.1, false);
    EXPECT_TRUE(e.constantSpeed());
    EXPECT_NEAR(e.firstContact(), 0.005, 1e-15);
    EXPECT_NEAR(e.depth(0.03), 4 * 0.025, 1e-15);
    EXPECT_EQ(e.speed(0.07), 4);
    EXPECT_EQ(e.acceleration(0.07), 0);
}

TEST(entryKinematics, velocityTableDepthIsTheTablesIntegral) {
    // 5 m/s falling to 1 m/s linearly over 0.04 s, then constant; keel 0.01 m above the surface
    const test::TempCase c(
        {{"constant/bodies", bodies("{type: velocityTable, times: [0, 0.04], velocities: [[0, -5], [0, -1]]}")}});
    const EntryKinematics e = EntryKinematics::read(c.get(), "wedge", 0.01, 0.1, false);
    EXPECT_FALSE(e.constantSpeed());
    auto depth = [](Real t) { return t <= 0.04 ? 5 * t - 50 * t * t - 0.01 : 0.12 + (t - 0.04) - 0.01; };
    for (const Real t : {0.01, 0.03, 0.05, 0.09}) EXPECT_NEAR(e.depth(t), depth(t), 1e-6) << t;
    // 5 t - 50 t^2 = 0.01: t = (5 - sqrt(25 - 2)) / 100
    EXPECT_NEAR(e.firstContact(), (5 - std::sqrt(23.0)) / 100, 1e-6);
    EXPECT_NEAR(e.speed(0.02), 3, 1e-9);
    EXPECT_NEAR(e.acceleration(0.02), -100, 1e-6);
}

TEST(entryKinematics, freeBodyFromItsRecord) {
    // a record of free fall from 1 m/s: c_y = 1 - t - g t^2 / 2
    test::TempCase c({{"constant/bodies", bodies("{type: free, mass: 10, centreOfMass: [0, 1], freeMotion: [y], "
                                                 "velocity: [0, -1]}")}});
    std::filesystem::create_directories(c.root() / "postProcessing" / "bodies" / "0");
    std::string record = "# Free body\n# Time c_x c_y v_x v_y a_x a_y F_x F_y theta omega alpha M\n";
    const Real g = 9.81;
    for (int k = 0; k <= 1000; ++k) {
        const Real t = 1e-4 * k;
        record += std::to_string(t) + " 0 " + std::to_string(1 - t - 0.5 * g * t * t) + " 0 " +
                  std::to_string(-1 - g * t) + " 0 " + std::to_string(-g) + " 0 0 0 0 0 0\n";
    }
    c.write("postProcessing/bodies/0/wedge.dat", record);
    const EntryKinematics e = EntryKinematics::read(c.get(), "wedge", 0.05, 0.1, false);
    EXPECT_EQ(e.motionType(), "free");
    // t + g t^2 / 2 = 0.05
    EXPECT_NEAR(e.firstContact(), (-1 + std::sqrt(1 + 2 * g * 0.05)) / g, 1e-5);
    EXPECT_NEAR(e.speed(0.06), 1 + g * 0.06, 1e-5);
    EXPECT_NEAR(e.depth(0.06), 0.06 + 0.5 * g * 0.06 * 0.06 - 0.05, 1e-6);
    EXPECT_NEAR(e.acceleration(0.05), g, 1e-3);
    // a record that turns is refused
    c.write("postProcessing/bodies/0/wedge.dat",
            "# Time c_x c_y v_x v_y a_x a_y F_x F_y theta omega alpha M\n0 0 1 0 -1 0 0 0 0 0.1 0 0 0\n"
            "0.1 0 0.9 0 -1 0 0 0 0 0.1 0 0 0\n");
    EXPECT_THAT(errorOf(c, 0.05), HasSubstr("without turning or sideways motion"));
}

TEST(entryKinematics, refusesWhatItCannotReportOn) {
    EXPECT_THAT(
        errorOf(test::TempCase({{"constant/bodies", bodies("{type: constantVelocity, velocity: [1, -4]}")}}), 0.01),
        HasSubstr("vertical entries"));
    EXPECT_THAT(errorOf(test::TempCase({{"constant/bodies", bodies("{type: constantVelocity, velocity: [0, -4], "
                                                                   "rotation: {type: constantRate, rate: 10}}")}}),
                        0.01),
                HasSubstr("bodies in translation"));
    // 4 m/s for 0.1 s does not reach a surface 1 m below
    EXPECT_THAT(errorOf(test::TempCase(
                            {{"constant/bodies", bodies("{type: velocityTable, times: [0], velocities: [[0, -4]]}")}}),
                        1),
                HasSubstr("does not reach the calm free surface"));
    EXPECT_THAT(errorOf(test::TempCase({{"constant/bodies", bodies("{type: fixed}")}}), 0.01),
                HasSubstr("sphSlamLoads reports on bodies that enter the water"));
    EXPECT_THAT(errorOf(test::TempCase(
                            {{"constant/bodies", std::string("bodies:\n  - name: box\n    motion: {type: fixed}\n")}}),
                        0.01),
                HasSubstr("no motion for body 'wedge'"));
}
