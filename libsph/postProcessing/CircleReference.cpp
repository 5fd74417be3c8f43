// Description
//     The slamming reference of a circular cylinder (shape type circle):
//     Cs = F / (0.5 rho D V^2) against von Karman, Wagner and Campbell & Weynberg's empirical
//     curve at the depth (SlammingTheory.hpp).

#include "postProcessing/SlammingReference.hpp"
#include "postProcessing/SlammingTheory.hpp"

namespace sph {

namespace {

class CircleReference : public SlammingReference {
public:
    explicit CircleReference(const Shape<2>& shape) : diameter_(shape.featureSize()) {}
    std::string describe() const override { return ", D = " + std::to_string(diameter_) + " m"; }
    std::string forceHeader(bool) const override {
        return "# force on the whole cylinder against its motion [N/m]; Cs = F / (0.5 rho D V^2), depth zeta = V tau at constant V\n"
               "time,tau,F,Cs,Cs_vonKarman,Cs_wagner,Cs_campbellWeynberg";
    }
    ForceSample sample(Real F, Real rho, Real V, Real dVdt, Real depth, bool) const override {
        ForceSample s;
        const Real q = 0.5 * rho * diameter_ * V * V;
        s.coefficient = F / q;
        s.vonKarman = slamming::cylinderForce(slamming::vonKarmanCylinderCs(), rho, diameter_, V, dVdt, depth);
        s.wagner = slamming::cylinderForce(slamming::wagnerCylinderCs(), rho, diameter_, V, dVdt, depth);
        s.empirical = slamming::campbellWeynbergCs(depth / diameter_);
        s.columns = {s.coefficient, s.vonKarman / q, s.wagner / q, s.empirical};
        return s;
    }
    std::string coefficientLabel(bool) const override { return "Cs = F/(0.5 rho D V^2)"; }
    std::vector<Comparison> compare(const Figures& f) const override {
        return {{"Cs (window mean)", f.coefficientMean, "von Karman 1929", slamming::vonKarmanCylinderCs()},
                {"Cs (window mean)", f.coefficientMean, "Wagner 1932", slamming::wagnerCylinderCs()},
                {"Cs (window mean)", f.coefficientMean, "Campbell & Weynberg 1980 (window mean)", f.empiricalMean}};
    }

private:
    Real diameter_;
};

const SlammingReferenceSelector<2>::Add<CircleReference> added("circle");

}  // namespace

}  // namespace sph
