#include "particles/SetAttributes.hpp"

#include <cstring>

namespace sph {

const std::vector<AttributeName>& knownAttributes() {
    using namespace attributes;
    static const std::vector<AttributeName> all{
        particleSpacing, domainMin,       domainMax,       symmetryPlane,  periodicAxes,     periodMin,
        periodMax,       dampingWallsMin, dampingWallsMax, dampingSurface, removedParticles, removedMass,
        removedMomentum, referencePoint,  displacement,    orientation,    centreOfMass,     bodyVelocity,
        angularVelocity, fluidForce,      fluidMoment,     generatedArm};
    return all;
}

const AttributeName* findAttribute(const std::string& name) {
    for (const AttributeName& a : knownAttributes())
        if (name == a.name) return &a;
    return nullptr;
}

namespace {

std::size_t exactLength(const AttributeName& a, int dimension) {
    switch (a.length) {
        case AttributeName::Length::one:
            return 1;
        case AttributeName::Length::two:
            return 2;
        case AttributeName::Length::dimension:
            return static_cast<std::size_t>(dimension);
        case AttributeName::Length::axial:
            return dimension == 3 ? 3 : 1;
        case AttributeName::Length::orientation:
            return dimension == 3 ? 4 : 1;
        case AttributeName::Length::perAxis:
        case AttributeName::Length::perPlane:
            break;
    }
    return 0;
}

}  // namespace

bool attributeLengthFits(const AttributeName& a, int dimension, std::size_t n) {
    if (a.length == AttributeName::Length::perAxis) return n <= static_cast<std::size_t>(dimension);
    if (a.length == AttributeName::Length::perPlane) return n == 2 || (n == 4 && dimension == 3);
    return n == exactLength(a, dimension);
}

std::string describeAttributeLength(const AttributeName& a) {
    switch (a.length) {
        case AttributeName::Length::one:
            return "1";
        case AttributeName::Length::two:
            return "2";
        case AttributeName::Length::dimension:
            return "the dimension";
        case AttributeName::Length::axial:
            return "1 in 2D, 3 in 3D";
        case AttributeName::Length::orientation:
            return "1 in 2D, 4 in 3D";
        case AttributeName::Length::perAxis:
            return "one per periodic axis";
        case AttributeName::Length::perPlane:
            return "2 per symmetry plane (2, or 4 in 3D)";
    }
    return "";
}

std::string expectedAttributeLength(const AttributeName& a, int dimension) {
    if (a.length == AttributeName::Length::perAxis) return "0 to " + std::to_string(dimension) + " numbers";
    if (a.length == AttributeName::Length::perPlane) return dimension == 3 ? "2 or 4 numbers" : "2 numbers";
    const std::size_t n = exactLength(a, dimension);
    return std::to_string(n) + (n == 1 ? " number" : " numbers");
}

}  // namespace sph
