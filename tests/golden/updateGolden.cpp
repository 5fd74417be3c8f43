// Description
//     updateGolden: recomputes and writes the golden files of tests/golden/ (pair terms, whole
//     steps). Run it (cmake --build build --target regenerateGolden) only for a change meant to
//     alter the results, and say why in the commit. The golden tests themselves only read
//     these files, so a test run can never pass by rewriting its own reference.

#include "PairTermOutputs.hpp"
#include "StepOutputs.hpp"

#include <cstdio>
#include <exception>

int main() {
    try {
        sph::golden::write("pairTerms", sph::golden::pairTermOutputs(), "tests/golden/PairTermOutputs.hpp");
        sph::golden::write("steps", sph::golden::stepOutputs(), "tests/golden/StepOutputs.hpp");
        std::printf("wrote %s and %s\n", sph::golden::path("pairTerms").c_str(), sph::golden::path("steps").c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "updateGolden: %s\n", e.what());
        return 1;
    }
}
