#include "solver/SolverSettings.hpp"

#include "dictionary/Dictionary.hpp"
#include "solver/MethodCompatibility.hpp"

namespace sph {

SchemeSettings SchemeSettings::read(const Case& c) {
    const Dictionary d = Dictionary::read(c.system("sphSchemes"), "sphSchemes");
    SchemeSettings s;
    s.kernel = d.word("kernel");
    s.hdx = d.scalar("hdx");
    const std::string density = d.word("density");
    s.density = density == "summation" ? SchemeSettings::Density::summation : SchemeSettings::Density::continuity;
    s.pressureGradient =
        d.word("pressureGradient") == "squared" ? PressureGradientForm::squared : PressureGradientForm::symmetric;
    const Dictionary viscosity = d.subDict("viscosity");
    using V = SchemeSettings::Viscosity;
    const std::string v = viscosity.word("type");
    s.viscosity = v == "artificial" ? V::artificial : v == "laminar" ? V::laminar : v == "stress" ? V::stress : V::none;
    if (s.artificial()) {
        s.alpha = viscosity.scalar("alpha");
        s.beta = viscosity.scalar("beta");
    }
    const Dictionary diffusion = d.subDict("densityDiffusion");
    const std::string type = diffusion.word("type");
    s.diffusion = type == "none"                ? DensityDiffusionType::none
                  : type == "molteniColagrossi" ? DensityDiffusionType::molteniColagrossi
                  : type == "antuono"           ? DensityDiffusionType::antuono
                                                : DensityDiffusionType::fourtakas;
    if (s.diffusion != DensityDiffusionType::none) s.delta = diffusion.scalar("delta");
    const Dictionary shifting = d.subDict("shifting");
    s.shifting = shifting.word("type") == "fickian";
    if (s.shifting) {
        s.shift.coefficient = shifting.scalar("coefficient");
        s.shift.maxShift = shifting.scalar("maxShift");
        if (shifting.has("surfaceDivergence")) s.surfaceDivergence = shifting.scalar("surfaceDivergence");
    }
    const Dictionary damping = d.subDict("damping");
    s.damping = damping.word("type") == "walls";
    if (s.damping) {
        s.dampingWidth = damping.scalar("width");
        if (damping.has("rate")) s.dampingRate = damping.scalar("rate");
    }
    s.noSlip = d.subDict("wallBoundary").word("slip") == "noSlip";
    s.integrator = d.word("integrator");
    s.arkodeRelativeTolerance = d.subDict("arkode").scalar("relativeTolerance");
    s.forceCoefficient = d.subDict("timeStep").scalar("forceCoefficient");
    s.viscousCoefficient = d.subDict("timeStep").scalar("viscousCoefficient");
    checkSchemeChoices(s, d);
    return s;
}

RunControl RunControl::read(const Case& c) {
    const Dictionary d = Dictionary::read(c.system("controlDict"), "controlDict");
    RunControl r;
    r.startFromLatest = d.word("startFrom") == "latestTime";
    r.startTime = d.scalar("startTime");
    r.endTime = d.scalar("endTime");
    r.writeInterval = d.scalar("writeInterval");
    r.timePrecision = static_cast<int>(d.integer("timePrecision"));
    r.CFL = d.scalar("CFL");
    if (d.has("maxDeltaT")) r.maxDeltaT = d.scalar("maxDeltaT");
    if (d.has("fixedDeltaT")) r.fixedDeltaT = d.scalar("fixedDeltaT");
    if (r.fixedDeltaT && r.maxDeltaT) d.error("fixedDeltaT", "give fixedDeltaT or maxDeltaT, not both");
    r.nThreads = static_cast<int>(d.integer("nThreads"));
    r.logInterval = d.integer("logInterval");
    if (d.has("domain")) {
        const Dictionary box = d.subDict("domain");
        r.domain = std::make_pair(box.scalarList("min"), box.scalarList("max"));
        r.domainWhere = box.where();
    }
    r.removeLeaving = d.word("leavingDomain") == "remove";
    r.densityRatio = d.subDict("limits").scalar("densityRatio");
    if (d.subDict("limits").has("speed")) r.speedLimit = d.subDict("limits").scalar("speed");
    return r;
}

}  // namespace sph
