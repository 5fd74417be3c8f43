// Description
//     "What the scene needs": the start-up report of sphSolve (and sphSolve -dryRun). From the
//     start state and the dictionaries it estimates what the scene is and what it could leave
//     out: the Froude number of an entry (gravity), the Reynolds number (viscosity), the Mach
//     number and the compressibility error the suite's c0 study implies, the particles per
//     wetted half-width, the resolution error its convergence study implies and the spacings
//     of a convergence study (sphStudy -proposeSpacings reads that line), and the symmetries the geometry and motion allow. The measured tables are etc/sceneEstimates.yaml.

#include "solver/Simulation.hpp"

#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "core/EtcFiles.hpp"
#include "dictionary/Dictionary.hpp"
#include "particles/ParticleBounds.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace sph {

namespace {

//- y(x) interpolated in log-log between the table's points, extended by its end segments
Real logInterpolate(const std::vector<Real>& x, const std::vector<Real>& y, Real at) {
    const std::size_t n = x.size();
    std::size_t k = 1;
    while (k + 1 < n && at > x[k]) ++k;
    const Real s = std::log(at / x[k - 1]) / std::log(x[k] / x[k - 1]);
    const Real sign = y[k] < 0 ? -1 : 1;
    return sign * std::exp((1 - s) * std::log(std::abs(y[k - 1])) + s * std::log(std::abs(y[k])));
}

struct EstimateTable {
    std::vector<Real> x, errorPercent;
};

EstimateTable readTable(const YAML::Node& root, const char* name, const char* xKey) {
    EstimateTable t;
    try {
        t.x = root[name][xKey].as<std::vector<Real>>();
        t.errorPercent = root[name]["errorPercent"].as<std::vector<Real>>();
    } catch (const YAML::Exception& e) {
        fail((etcDir() / "sceneEstimates.yaml").string() + ": " + name + ": " + e.msg);
    }
    if (t.x.size() < 2 || t.x.size() != t.errorPercent.size())
        fail((etcDir() / "sceneEstimates.yaml").string() + ": " + name + ": expected two or more points");
    return t;
}

std::string g3(Real v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

}  // namespace

template <int D>
void Simulation<D>::reportScene() const {
    const ParticleSet& fluid = sys_.fluid();
    if (fluid.size() == 0 || eos_.gas()) return;  // (a gas: the shock tube has no such scene)
    YAML::Node estimates;
    try {
        estimates = YAML::LoadFile((etcDir() / "sceneEstimates.yaml").string());
    } catch (const YAML::Exception& e) { fail((etcDir() / "sceneEstimates.yaml").string() + ": " + e.msg); }
    const EstimateTable compressibility = readTable(estimates, "compressibility", "mach");
    const EstimateTable resolution = readTable(estimates, "resolution", "particlesPerHalfWidth");

    const Real dx = sys_.dx(), t0 = sys_.time(), T = control_.endTime - t0;
    const BoundBox<D> water = positionBounds<D>(fluid);
    const Vec<D> size = water.max - water.min + Vec<D>::Constant(dx);
    const Real depth = size[D - 1], g = gravity_.norm();

    // the entering body: the first that moves down at the start (prescribed, or its particles' velocity)
    int body = -1;
    Vec<D> velocity = Vec<D>::Zero();
    BoundBox<D> box{};
    for (std::size_t k = 0; k < sys_.solidCount() && body < 0; ++k) {
        const ParticleSet& s = sys_.solid(k);
        if (s.size() == 0) continue;
        Vec<D> v = Vec<D>::Zero();
        if (bodies_.motion(k)) {
            if (!bodies_.motion(k)->translates()) continue;
            v = bodies_.motion(k)->velocity(t0);
        } else {
            const auto vs = s.vectors<D>(fields::velocity);
            for (std::size_t i = 0; i < s.size(); ++i) v += vs[i] / static_cast<Real>(s.size());
        }
        if (D == 1 || !(v[D - 1] < 0)) continue;
        body = static_cast<int>(k);
        velocity = v;
        box = positionBounds<D>(s);
    }
    // the speed scale: the body's entry speed, sqrt(2 g H) under gravity, or else the largest
    // particle speed at the start (a lid, a moving wall); none where everything is at rest
    Real V = 0;
    if (body >= 0)
        V = -velocity[D - 1];
    else if (g > 0)
        V = std::sqrt(2 * g * depth);
    else
        for (const ParticleSet& set : sys_.sets())
            if (set.hasField(fields::velocity)) {
                const auto v = set.vectors<D>(fields::velocity);
                for (std::size_t i = 0; i < set.size(); ++i) V = std::max<Real>(V, v[i].norm());
            }
    // the body's half-breadth: half its narrower horizontal extent (a hull's breadth, not its
    // length), or all of it from a symmetry plane
    Real halfBreadth = 0;
    if (body >= 0)
        for (int a = 0; a + 1 < D; ++a) {
            const Real half = (box.max[a] - box.min[a] + dx) / (symmetry_.mirrors(a) ? 1 : 2);
            halfBreadth = a == 0 ? half : std::min(halfBreadth, half);
        }
    const Real L = body >= 0 ? halfBreadth : depth;

    std::printf("What the scene needs (sphSolve's estimates, etc/doc/method.md \"What a case needs\"):\n");
    {
        std::string scene = std::to_string(D) + "D, water " + g3(size[0]);
        for (int a = 1; a < D; ++a) scene += " x " + g3(size[a]);
        scene += " m";
        if (body >= 0)
            scene += "; body '" + sys_.solid(body).name() + "' entering at " + g3(V) + " m/s, half-breadth " +
                     g3(halfBreadth) + " m";
        else if (g > 0)
            scene += "; no body entering: a free-surface flow, its speed scale sqrt(2 g H) = " + g3(V) +
                     " m/s over the depth H = " + g3(depth) + " m";
        else if (V > 0)
            scene += "; no body entering, no gravity: the speed scale is the largest particle speed at the start, " +
                     g3(V) + " m/s, over the fluid's height " + g3(depth) + " m";
        else
            scene +=
                "; no body entering, no gravity, everything at rest at the start: no speed scale, so no "
                "Reynolds or Mach number";
        std::printf("  Scene        %s\n", scene.c_str());
    }
    if (body >= 0 && T > 0) {
        // hydrostatic against dynamic pressure at the run's last depth: g (V T) / V^2
        const Real gEarth = g > 0 ? g : 9.81, ratio = gEarth * T / V;
        const Real froude = V / std::sqrt(gEarth * L);
        std::string advice;
        if (g > 0 && ratio < 0.02)
            advice =
                ": gravity changes the loads by about this share; switch it off (fluidProperties gravity) to "
                "make a constant-speed entry self-similar";
        else if (g > 0)
            advice = ": gravity matters over this run; keep it";
        else if (ratio < 0.05)
            advice = ": off is right (on, it would change the loads by about this share)";
        else
            advice =
                ": gravity would matter over this run; switch it on (fluidProperties gravity) if the loads "
                "after the impact are wanted";
        std::printf(
            "  Gravity      %s; Froude number V/sqrt(g L) = %s, hydrostatic over dynamic pressure at the "
            "last depth g (V T)/V^2 = %s (%s%%)%s\n",
            g > 0 ? "on" : "off", g3(froude).c_str(), g3(ratio).c_str(), g3(100 * ratio).c_str(), advice.c_str());
    } else if (body < 0) {
        std::printf("  Gravity      %s%s\n", g > 0 ? "on" : "off",
                    g > 0 ? ": it drives the flow" : ": the flow is driven by its walls, a body force or its start");
    }
    if (V > 0) {
        const bool given = nu_ > 0;
        const Real nu = given ? nu_ : 1e-6, Re = V * L / nu;
        std::string advice;
        if (scheme_.newtonian() && Re > 1e4)
            advice = ": the viscous stresses are about 1/Re of the pressure; the " +
                     std::string(scheme_.laminar() ? "laminar" : "stress") +
                     " viscosity (sphSchemes viscosity) costs a condition on the step and buys nothing the "
                     "loads need: the artificial viscosity would do";
        else if (!scheme_.newtonian() && Re < 1e3)
            advice = ": viscosity shapes this flow; use a laminar viscosity (sphSchemes viscosity) with nu";
        else if (scheme_.newtonian())
            advice = ": the Newtonian viscosity is needed";
        else
            advice = ": inviscid is right; the artificial viscosity is there for stability, not physics";
        std::printf("  Viscosity    Reynolds number V L/nu = %s (L = %s m, nu = %s m^2/s%s)%s\n", g3(Re).c_str(),
                    g3(L).c_str(), g3(nu).c_str(), given ? "" : ", water's: constant/fluidProperties has none",
                    advice.c_str());
    }
    if (V > 0) {
        const Real Ma = V / eos_.c0;
        std::string estimate;
        if (body >= 0) {
            const Real c = logInterpolate(compressibility.x, compressibility.errorPercent,
                                          std::clamp(Ma, compressibility.x.front(), compressibility.x.back() * 2));
            char text[256];
            std::snprintf(text, sizeof text,
                          "; the wedge's c0 study puts C_F %.2g%% %s at this Mach number (%.2g%% at %.2g)", std::abs(c),
                          c < 0 ? "low" : "high", std::abs(compressibility.errorPercent.back()),
                          compressibility.x.back());
            estimate = text;
        }
        std::string advice = Ma > 0.11 ? ": raise c0 to 10 or more times the flow's largest speed, where the flow "
                                         "reaches this one (a still tank does not)"
                             : Ma < 0.01 && body < 0
                                 ? ": c0 could be lower (the steps scale with c0; 10 times the speed is usual)"
                                 : "";
        std::printf("  Sound        Mach number V/c0 = %s: the density varies by about Ma^2 = %s%%%s%s\n",
                    g3(Ma).c_str(), g3(100 * Ma * Ma).c_str(), estimate.c_str(), advice.c_str());
    }
    if (body >= 0) {
        // the geometric wetted half-width at penetration d: the body's half-breadth at the still
        // water level, from its particles in a layer dx thick there (plus half a spacing to its surface)
        const ParticleSet& s = sys_.solid(body);
        const auto x = s.vectors<D>(fields::position);
        const Real keel = box.min[D - 1] - dx / 2, level = water.max[D - 1] + dx / 2;
        Vec<D> axis = (box.min + box.max) / 2;
        for (const auto& plane : symmetry_.planes()) axis[plane.axis] = plane.position;
        // (the narrower horizontal half-width of the body's particles in a slab dx thick at that
        // height: a ring's radius, a hull's half-breadth; half-open, so that of lattice layers,
        // which lie on the slab's faces, the lower counts)
        auto halfWidth = [&](Real t) {
            const Real d = level - (keel - V * (t - t0));  // the keel's depth below the level at t
            if (d <= 0) return Real(0);
            const Real eps = 1e-6 * dx;
            Vec<D> w = Vec<D>::Zero();
            for (std::size_t i = 0; i < s.size(); ++i) {
                const Real above = x[i][D - 1] - keel - d;
                if (above < -dx / 2 - eps || above >= dx / 2 - eps) continue;
                for (int a = 0; a + 1 < D; ++a) w[a] = std::max(w[a], std::abs(x[i][a] - axis[a]) + dx / 2);
            }
            Real narrowest = w[0];
            for (int a = 1; a + 1 < D; ++a) narrowest = std::min(narrowest, w[a]);
            return narrowest;
        };
        Real start = t0 + T / 4, end = control_.endTime;  // (sphSlamLoads' default window)
        const std::filesystem::path slamDict = case_.system("slamLoadsDict");
        bool fromDict = false;
        if (std::filesystem::is_regular_file(slamDict)) {
            const Dictionary d = Dictionary::read(slamDict, "slamLoadsDict");
            if (d.word("body") == s.name() && d.has("window")) {
                const std::vector<Real> w = d.scalarList("window");
                if (w.size() == 2) start = w[0], end = w[1], fromDict = true;
            }
        }
        const Real n0 = halfWidth(start) / dx, n1 = halfWidth(end) / dx;
        std::string estimate;
        if (n0 > 0 && n0 < resolution.x.front()) {
            char text[256];
            std::snprintf(text, sizeof text,
                          "; fewer than in wedgeEntry's coarsest run (%.3g, C_F %+.2g%%): expect a larger resolution "
                          "error; refine dx for loads within a few percent",
                          resolution.x.front(), resolution.errorPercent.front());
            estimate = text;
        } else if (n0 > 0) {
            const Real e = logInterpolate(resolution.x, resolution.errorPercent, n0);
            char text[320];
            std::snprintf(text, sizeof text,
                          "; wedgeEntry's convergence puts C_F's resolution error near %+.2g%% at %.3g (%+.2g%% at "
                          "%.3g, %+.2g%% at %.3g: a guide for other bodies)",
                          e, n0, resolution.errorPercent.front(), resolution.x.front(), resolution.errorPercent.back(),
                          resolution.x.back());
            estimate = text;
        }
        std::printf(
            "  Resolution   particles per geometric wetted half-width (the body's half-breadth at the still "
            "water level over dx; Wagner's wetted half-width is larger: pi/2 of it for a wedge): %.3g at "
            "t = %.4g s, %.3g at t = %.4g s (%s)%s\n",
            n0, start, n1, end, fromDict ? "slamLoadsDict's window" : "a quarter into the run and its end",
            estimate.c_str());
        if (n0 > 0) {
            // the spacings at which this body has the counts of wedgeEntry's convergence runs
            // (sphStudy -proposeSpacings reads the bracketed list of this line)
            std::string counts, errors, spacings;
            for (std::size_t k = 0; k < resolution.x.size(); ++k) {
                const char* comma = k ? ", " : "";
                counts += comma + g3(resolution.x[k]);
                errors += comma + std::string(resolution.errorPercent[k] > 0 ? "+" : "") +
                          g3(resolution.errorPercent[k]) + "%";
                spacings += comma + g3(n0 * dx / resolution.x[k]);
            }
            std::printf(
                "  Convergence  the spacings that give the counts of wedgeEntry's convergence runs at t = %.4g s "
                "(%s particles; C_F %s there): [%s] m (sphStudy -proposeSpacings)\n",
                start, counts.c_str(), errors.c_str(), spacings.c_str());
        }
    }
    {
        // a vertical plane about which every set and the motion are symmetric, not yet used
        const Vec<D> centre = body >= 0 ? Vec<D>((box.min + box.max) / 2) : Vec<D>((water.min + water.max) / 2);
        std::string planes, used;
        for (int a = 0; a + 1 < D; ++a) {
            if (symmetry_.mirrors(a)) {
                used += std::string(used.empty() ? "" : ", ") + "xyz"[a] + " (a symmetry plane)";
                continue;
            }
            if (sys_.periodic()[a] || gravity_[a] != 0) continue;
            bool symmetric = true;
            for (const ParticleSet& set : sys_.sets()) {
                if (!symmetric) break;
                if (set.hasField(fields::velocity)) {  // (motion along the axis: a lid, a sliding wall, a body)
                    const auto v = set.vectors<D>(fields::velocity);
                    for (std::size_t i = 0; symmetric && i < set.size(); ++i) symmetric = v[i][a] == 0;
                }
                const auto p = set.vectors<D>(fields::position);
                std::vector<Real> left, right;
                for (std::size_t i = 0; i < set.size(); ++i)
                    (p[i][a] < centre[a] ? left : right).push_back(std::abs(p[i][a] - centre[a]));
                if (left.size() != right.size()) symmetric = false;
                std::sort(left.begin(), left.end());
                std::sort(right.begin(), right.end());
                for (std::size_t i = 0; symmetric && i < left.size(); ++i)
                    symmetric = std::abs(left[i] - right[i]) < dx / 4;
            }
            if (symmetric) planes += std::string(planes.empty() ? "" : ", ") + "xyz"[a] + " = " + g3(centre[a]) + " m";
        }
        if (!planes.empty())
            std::printf(
                "  Symmetry     the geometry and the motion are symmetric about %s: a symmetry plane there "
                "(sphGenerateDict symmetryPlane) halves the particles and the time for each\n",
                planes.c_str());
        else
            std::printf("  Symmetry     %s\n",
                        used.empty()
                            ? "none the geometry and the motion allow"
                            : ("used: " + used + "; no other plane the geometry and the motion allow").c_str());
    }
    std::printf("\n");
}

#define SPH_SCENE_REPORT(D) template void Simulation<D>::reportScene() const;
SPH_SCENE_REPORT(1)
SPH_SCENE_REPORT(2)
SPH_SCENE_REPORT(3)

}  // namespace sph
