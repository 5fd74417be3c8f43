// Description
//     The slamming reference of a cone (3D, shape type cone): the self-similar coefficient
//     C = F tan^3(beta) / (rho V^2 zeta^2) (F tan^3(beta) / (rho V^4 tau^2) at constant V) against
//     Wagner's 256/pi^3 = 8.256 and von Karman's 4 (SlammingTheory.hpp).

#include "geometry/Cone.hpp"
#include "postProcessing/SlammingReference.hpp"
#include "postProcessing/SlammingTheory.hpp"

namespace sph {

namespace {

class ConeReference : public SlammingReference {
public:
    explicit ConeReference(const Shape<3>& shape) : beta_(dynamic_cast<const Cone&>(shape).deadrise()) {}
    std::string describe() const override {
        return ", deadrise " + std::to_string(beta_ * 180 / M_PI).substr(0, 6) + " deg";
    }
    std::string forceHeader(bool) const override {
        return "# force on the whole cone against its motion [N]; C = F tan^3(beta) / (rho V^2 zeta^2) (zeta = V tau "
               "at constant V)\ntime,tau,F,C,F_wagner,F_vonKarman";
    }
    ForceSample sample(Real F, Real rho, Real V, Real dVdt, Real depth, bool) const override {
        ForceSample s;
        s.coefficient = F * std::pow(std::tan(beta_), 3) / (rho * V * V * depth * depth);
        s.wagner = slamming::coneForce(4 / M_PI, rho, beta_, V, dVdt, depth);
        s.vonKarman = slamming::coneForce(1, rho, beta_, V, dVdt, depth);
        s.columns = {s.coefficient, s.wagner, s.vonKarman};
        return s;
    }
    std::string coefficientLabel(bool constant) const override {
        return constant ? "C = F tan^3(beta)/(rho V^4 tau^2)" : "C = F tan^3(beta)/(rho V^2 zeta^2)";
    }
    std::vector<Comparison> compare(const Figures& f) const override {
        return {{"C (window mean)", f.coefficientMean, "Wagner (flat disc)", slamming::wagnerConeCoefficient()},
                {"C (window mean)", f.coefficientMean, "von Karman 1929 (flat disc)",
                 slamming::vonKarmanConeCoefficient()}};
    }

private:
    Real beta_;
};

const SlammingReferenceSelector<3>::Add<ConeReference> added("cone");

}  // namespace

}  // namespace sph
