// Description
//     sphSlamLoads: the slamming report of a body entering water, from the forces and
//     surfacePressure function objects a run recorded (postProcessing/). Reads
//     system/slamLoadsDict; writes postProcessing/sphSlamLoads/<body>/ (summary, CSV, PNG).

#include "case/Application.hpp"
#include "dictionary/Dictionary.hpp"
#include "postProcessing/SlamLoads.hpp"

#include <iostream>

int main(int argc, char** argv) {
    sph::ArgList args("sphSlamLoads",
                      "Reports the slamming loads on a body entering water: force and slamming coefficient\n"
                      "against Wagner, von Karman and Zhao-Faltinsen (wedges) or the cylinder curves, the\n"
                      "pressure profiles against x/(V tau) and the spray root. Reads system/slamLoadsDict\n"
                      "and the case's postProcessing/; writes postProcessing/sphSlamLoads/<body>/.\n"
                      "-time a:b keeps the samples in those ranges; -latestTime reads only the latest run.",
                      {{"listKeys", "", "print the keys of system/slamLoadsDict, and exit"}}, true);
    return sph::runApplication(args, argc, argv, [&](const sph::ArgList& a) {
        if (a.found("listKeys")) {
            std::cout << sph::documentSchema("slamLoadsDict");
            return;
        }
        sph::SlamLoadsOptions options;
        options.latestRunOnly = a.found("latestTime");
        if (a.found("time")) options.timeRanges = a.value("time");
        const auto folder = sph::reportSlamLoads(sph::Case(a.casePath()), options);
        std::cout << "Wrote " << folder.string() << "\n";
    });
}
