#pragma once
// Description
//     The attributes a particle set carries (numbers constant over the set, written in its
//     particle file's field data): each with its name, its length and what it means. The
//     reader checks every attribute of a file against this list (an unknown name or a wrong
//     length is an error naming the file), and code reads and writes them through these
//     names (ParticleSet::attribute, setAttribute), so that a misspelt one cannot compile.

#include <string>
#include <vector>

namespace sph {

struct AttributeName {
    enum class Length {
        one,  // a number
        two,  // two numbers
        dimension,  // a point or vector: the set's dimension of numbers
        axial,  // an axial vector: 1 number in 2D (about z), 3 in 3D
        orientation,  // 1 number in 1D and 2D (the angle about z), 4 in 3D (a unit quaternion w x y z)
        perAxis,  // one number per listed axis (0 to the dimension)
        perPlane  // two numbers per symmetry plane (one or two planes)
    };
    const char* name;
    Length length;
    const char* meaning;
};

namespace attributes {
// the fluid set's
inline constexpr AttributeName particleSpacing{"particleSpacing", AttributeName::Length::one,
                                               "the particle spacing dx of the generation [m]"};
inline constexpr AttributeName domainMin{"domainMin", AttributeName::Length::dimension,
                                         "the lower corner of the run's domain [m] (written by sphSolve)"};
inline constexpr AttributeName domainMax{"domainMax", AttributeName::Length::dimension,
                                         "the upper corner of the run's domain [m] (written by sphSolve)"};
inline constexpr AttributeName symmetryPlane{"symmetryPlane", AttributeName::Length::perPlane,
                                             "each symmetry plane's axis (0, 1, 2) and position on it [m]"};
inline constexpr AttributeName periodicAxes{"periodicAxes", AttributeName::Length::perAxis,
                                            "the periodic axes (0, 1, 2)"};
inline constexpr AttributeName periodMin{"periodMin", AttributeName::Length::perAxis,
                                         "the lower end of each periodic axis' period [m]"};
inline constexpr AttributeName periodMax{"periodMax", AttributeName::Length::perAxis,
                                         "the upper end of each periodic axis' period [m]"};
inline constexpr AttributeName dampingWallsMin{"dampingWallsMin", AttributeName::Length::dimension,
                                               "the damping zone's lower walls [m] (fixed at the first start)"};
inline constexpr AttributeName dampingWallsMax{"dampingWallsMax", AttributeName::Length::dimension,
                                               "the damping zone's upper walls [m] (fixed at the first start)"};
inline constexpr AttributeName dampingSurface{"dampingSurface", AttributeName::Length::one,
                                              "the height of the damping zone's free surface [m]"};
inline constexpr AttributeName removedParticles{"removedParticles", AttributeName::Length::one,
                                                "fluid particles removed leaving the domain since generation"};
inline constexpr AttributeName removedMass{"removedMass", AttributeName::Length::one,
                                           "the mass of the fluid particles removed [kg]"};
inline constexpr AttributeName removedMomentum{"removedMomentum", AttributeName::Length::dimension,
                                               "the momentum of the fluid particles removed [kg m/s]"};
// a body's
inline constexpr AttributeName referencePoint{"referencePoint", AttributeName::Length::dimension,
                                              "the point moments are taken about and the body turns about [m]"};
inline constexpr AttributeName displacement{"displacement", AttributeName::Length::dimension,
                                            "the reference point's displacement since generation [m]"};
inline constexpr AttributeName orientation{"orientation", AttributeName::Length::orientation,
                                           "the body's turn since generation [rad, or a quaternion]"};
inline constexpr AttributeName centreOfMass{"centreOfMass", AttributeName::Length::dimension,
                                            "a free body's centre of mass [m]"};
inline constexpr AttributeName bodyVelocity{"bodyVelocity", AttributeName::Length::dimension,
                                            "a free body's velocity [m/s]"};
inline constexpr AttributeName angularVelocity{"angularVelocity", AttributeName::Length::axial,
                                               "a free body's angular velocity [rad/s]"};
inline constexpr AttributeName fluidForce{"fluidForce", AttributeName::Length::dimension,
                                          "the fluid's force on a free body, for the next step [N]"};
inline constexpr AttributeName fluidMoment{"fluidMoment", AttributeName::Length::axial,
                                           "the fluid's moment on a free body about its centre of mass [N m]"};
inline constexpr AttributeName generatedArm{"generatedArm", AttributeName::Length::dimension,
                                            "a free body's centre of mass less its reference point at generation [m]"};
}  // namespace attributes

//- Every attribute a particle set may carry
const std::vector<AttributeName>& knownAttributes();
//- The known attribute of that name, or null
const AttributeName* findAttribute(const std::string& name);
//- Whether n numbers fit the attribute in a set of that dimension (perAxis: 0 to the dimension)
bool attributeLengthFits(const AttributeName& a, int dimension, std::size_t n);
//- The length rule in words, for any dimension ("the dimension", "1 in 2D, 4 in 3D")
std::string describeAttributeLength(const AttributeName& a);
//- The length the attribute expects, in words ("3 numbers", "1 to 3 numbers")
std::string expectedAttributeLength(const AttributeName& a, int dimension);

}  // namespace sph
