// Golden tests (as LAMMPS's force-style tests): every variant of the two neighbour passes on
// one fixed, disordered particle configuration with walls (tests/golden/PairTermOutputs.hpp),
// against the values stored in tests/golden/pairTerms.yaml. A change that alters any term's
// output shows here; when the change is intended, regenerate the file with
//   cmake --build build --target regenerateGolden
// and say why in the commit. The analytic tests (pairTermsTest.cpp) say whether the terms
// are right; these say whether they changed.

#include "CompareGolden.hpp"
#include "PairTermOutputs.hpp"

TEST(golden, everyPairTermVariantMatchesItsStoredOutput) {
    sph::golden::expectMatchesStored("pairTerms", sph::golden::pairTermOutputs());
}
