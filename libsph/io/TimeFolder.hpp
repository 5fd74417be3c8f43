#pragma once
// Description
//     Writing and reading a whole time folder: one <set>.vtp per particle set. A folder is
//     written beside its final name and swapped in only when complete, so a failure never
//     leaves a half-written or emptied time folder; the .pvd series are then rebuilt.

#include "case/Case.hpp"
#include "particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace sph {

void writeTimeFolder(const Case& c, const std::string& timeName, double time, const std::vector<ParticleSet>& sets);

//- Tidies what a killed writer left: a staging folder (.<time>.writing.<pid>) of a process
//  no longer running is removed; a replaced folder (.<time>.previous.<pid>) whose swap did
//  not finish is put back under its name. Returns how many it found.
int recoverInterruptedWrites(const Case& c);

//- Every set in a time folder, sorted by name
std::vector<ParticleSet> readTimeFolder(const Case& c, const std::string& timeName, double* time = nullptr);

}  // namespace sph
