// Description
//     sphSolve: the weakly compressible SPH solver. Runs a case from its start time folder
//     (system/controlDict: startFrom) to endTime, writing time folders and the .pvd series.
//     Reads system/controlDict, system/sphSchemes and constant/fluidProperties.

#include "case/Application.hpp"
#include "dictionary/Dictionary.hpp"
#include "solver/Simulation.hpp"

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
    sph::ArgList args("sphSolve",
                      "Runs the weakly compressible SPH solver on a case, from its start time folder to endTime.\n"
                      "Reads system/controlDict, system/sphSchemes and constant/fluidProperties\n"
                      "(every key: etc/doc/dictionaries.md, or -listKeys). Ctrl-C writes the current state.",
                      {{"listKeys", "", "print the keys of the dictionaries sphSolve reads, and exit"},
                       {"dryRun", "", "read and check the case and set the run up, then exit without a step"}});
    int status = 0;
    const int frame = sph::runApplication(args, argc, argv, [&](const sph::ArgList& a) {
        if (a.found("listKeys")) {
            for (const char* d : {"controlDict", "sphSchemes", "fluidProperties", "bodies"})
                std::cout << sph::documentSchema(d);
            return;
        }
        status = sph::runSolver(sph::Case(a.casePath()), a.found("dryRun"));
    });
    return frame != 0 ? frame : status;
}
