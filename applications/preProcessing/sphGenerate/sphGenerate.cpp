// Description
//     sphGenerate: builds the initial particle sets of a case and writes them to 0/.
//     Reads system/sphGenerateDict, system/sphSchemes and constant/fluidProperties; writes
//     0/<set>.vtp (fluid, walls, one per body) and the <set>.pvd series at the case root.
//     Everything is checked and generated before anything is written.

#include "case/Application.hpp"
#include "core/Error.hpp"
#include "core/FormatPoint.hpp"
#include "core/Memory.hpp"
#include "core/RunId.hpp"
#include "dictionary/Dictionary.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/TimeFolder.hpp"

#include <cstdio>
#include <iostream>

namespace {

template <int D>
void generate(const sph::Case& c) {
    const auto spec = sph::GenerationSpec<D>::read(c);
    // what it will take, before anything is generated: refuse what the machine cannot hold
    const auto estimate = sph::estimateGeneration<D>(spec);
    const double need = estimate.particles * sph::GenerationEstimate::bytesPerParticle(D);
    const double have = sph::availableMemoryBytes();
    const bool large = estimate.particles > 2e6 || estimate.latticePoints > 2e7;
    if (need > have)
        sph::fail(c.system("sphGenerateDict").string() + ": 'dx' = " + sph::formatNumber(spec.dx()) +
                  " m would make up to " + sph::formatNumber(estimate.particles) + " particles and need about " +
                  sph::formatBytes(need) + " of memory; the machine has " + sph::formatBytes(have) +
                  " available. Raise dx (each doubling divides the count by " + std::to_string(1 << D) +
                  ") or make the regions smaller");
    if (large) {
        std::printf(
            "Estimated: up to %.3g particles, %.3g lattice points to visit, about %s of memory (%s available)\n",
            estimate.particles, estimate.latticePoints, sph::formatBytes(need).c_str(), sph::formatBytes(have).c_str());
        std::fflush(stdout);
    }
    const auto sets = sph::generateParticles<D>(spec, large);

    std::printf("Generating %dD particles: dx = %g m, h = %g m (hdx %g), kernel %s, support %g m, lattice %s\n", D,
                spec.dx(), spec.h, spec.h / spec.dx(), spec.kernel.c_str(), spec.support,
                spec.lattice.staggered ? "staggered" : "cartesian");
    std::printf("Wall and body layers: %d (ceil(support / dx))\n\n", spec.layers);
    std::printf("    %-16s %-6s %12s %14s\n", "set", "kind", "particles", "mass [kg]");
    std::size_t total = 0, bytes = 0;
    for (const auto& set : sets) {
        sph::Real mass = 0;
        for (const auto m : set.field(sph::fields::mass).values) mass += m;
        std::printf("    %-16s %-6s %12zu %14.6g\n", set.name().c_str(), sph::kindName(set.kind()).c_str(), set.size(),
                    mass);
        total += set.size();
        bytes += set.bytes();
    }
    std::printf("    %-16s %-6s %12zu\n\n", "total", "", total);
    std::printf("Particle state (all fields, %s precision): %.2f MiB\n",
                sizeof(sph::Real) == sizeof(double) ? "double" : "single", bytes / 1048576.0);

    const auto times = c.times();
    sph::writeTimeFolder(c, "0", 0.0, sets);
    std::printf("Run id: %s\n", sph::runId().c_str());
    std::printf("Wrote %s and the .pvd series\n",
                std::filesystem::absolute(c.timePath("0")).lexically_normal().string().c_str());
    for (const auto& t : times)
        if (t.value > 0) {
            std::printf("Warning: later time folders (from %s on) hold results of earlier particles\n", t.name.c_str());
            break;
        }
}

}  // namespace

int main(int argc, char** argv) {
    sph::ArgList args("sphGenerate",
                      "Builds the initial particle sets of a case (fluid, walls, bodies) and writes them to 0/.\n"
                      "Reads system/sphGenerateDict, system/sphSchemes and constant/fluidProperties\n"
                      "(every key: etc/doc/dictionaries.md, or -listKeys).",
                      {{"listKeys", "", "print the keys of the dictionaries sphGenerate reads, and exit"}});
    return sph::runApplication(args, argc, argv, [](const sph::ArgList& a) {
        if (a.found("listKeys")) {
            for (const char* d : {"sphGenerateDict", "sphSchemes", "fluidProperties"})
                std::cout << sph::documentSchema(d);
            return;
        }
        const sph::Case c(a.casePath());
        switch (sph::caseDimension(c)) {
            case 1:
                generate<1>(c);
                break;
            case 2:
                generate<2>(c);
                break;
            default:
                generate<3>(c);
                break;
        }
    });
}
