// Description
//     The slamming reference of a wedge (shape type wedge): C_F = F / (rho V^2 zeta) against
//     Wagner, von Karman and, at 30 degrees, Zhao & Faltinsen's similarity solution; the
//     window-mean profile's peak Cp_max and its height z = s tan(beta) - 1 (over V tau); the
//     spray root per sample (SlammingTheory.hpp).

#include "geometry/Polygon.hpp"
#include "postProcessing/SlammingReference.hpp"
#include "postProcessing/SlammingTheory.hpp"

namespace sph {

namespace {

class WedgeReference : public SlammingReference {
public:
    explicit WedgeReference(const Shape<2>& shape) {
        const auto& v = dynamic_cast<const Polygon&>(shape).vertices();
        beta_ = std::atan2(v[1].y() - v[0].y(), v[1].x() - v[0].x());
    }
    std::string describe() const override {
        return ", deadrise " + std::to_string(beta_ * 180 / M_PI).substr(0, 6) + " deg";
    }
    std::string forceHeader(bool constant) const override {
        return std::string(
                   "# force on the whole wedge against its motion [N/m]; C_F = F / (rho V^2 zeta) (V tau at constant V)\n") +
               "time,tau,F,C_F,F_wagner,F_vonKarman" +
               (constant && slamming::zhaoFaltinsen(beta_) ? ",F_zhaoFaltinsen" : "");
    }
    ForceSample sample(Real F, Real rho, Real V, Real dVdt, Real depth, bool constant) const override {
        ForceSample s;
        const Real scale = rho * V * V * depth;
        s.coefficient = F / scale;
        s.wagner = slamming::wedgeForce(slamming::wagnerWedgeCF(beta_), rho, V, dVdt, depth);
        s.vonKarman = slamming::wedgeForce(slamming::vonKarmanWedgeCF(beta_), rho, V, dVdt, depth);
        s.columns = {s.coefficient, s.wagner, s.vonKarman};
        if (constant)
            if (const auto zf = slamming::zhaoFaltinsen(beta_)) s.columns.push_back(zf->CF * scale);
        return s;
    }
    std::string coefficientLabel(bool constant) const override {
        return constant ? "C_F = F/(rho V^3 tau)" : "C_F = F/(rho V^2 zeta)";
    }
    Real surfaceHeight(Real s) const override { return s * std::tan(beta_) - 1; }
    std::vector<Comparison> compare(const Figures& f) const override {
        std::vector<Comparison> c{
            {"C_F (window mean)", f.coefficientMean, "Wagner 1932", slamming::wagnerWedgeCF(beta_)},
            {"C_F (window mean)", f.coefficientMean, "von Karman 1929", slamming::vonKarmanWedgeCF(beta_)}};
        if (!std::isnan(f.cpMax))
            c.push_back({"Cp_max (window-mean profile)", f.cpMax, "Wagner 1932", slamming::wagnerWedgeCpMax(beta_)});
        if (!std::isnan(f.zPeak))
            c.push_back({"z_max/(V tau) (window-mean profile)", f.zPeak, "Wagner 1932", slamming::wagnerWedgeZMax()});
        if (const auto zf = slamming::zhaoFaltinsen(beta_)) {
            c.push_back({"C_F (window mean)", f.coefficientMean, "Zhao & Faltinsen 1993", zf->CF});
            if (!std::isnan(f.cpMax))
                c.push_back({"Cp_max (window-mean profile)", f.cpMax, "Zhao & Faltinsen 1993", zf->CpMax});
            if (!std::isnan(f.zPeak))
                c.push_back({"z_max/(V tau) (window-mean profile)", f.zPeak, "Zhao & Faltinsen 1993", zf->zMax});
            if (f.sprayCount)
                c.push_back({"z_max/(V tau) (spray root per sample; window mean)", f.sprayMean, "Zhao & Faltinsen 1993",
                             zf->zMax});
        }
        return c;
    }

private:
    Real beta_;  // deadrise
};

const SlammingReferenceSelector<2>::Add<WedgeReference> added("wedge");

}  // namespace

}  // namespace sph
