// Golden whole steps: each integrator, and the main method branches, five steps on a small
// case (tests/golden/StepOutputs.hpp), against the state stored in tests/golden/steps.yaml.
// A change meant to keep the results (a refactoring) must pass unchanged; one meant to alter
// them regenerates the file (cmake --build build --target regenerateGolden) and says why.

#include "CompareGolden.hpp"
#include "StepOutputs.hpp"

TEST(golden, fiveStepsOfEachIntegratorMatchTheStoredState) {
    sph::golden::expectMatchesStored("steps", sph::golden::stepOutputs());
}
