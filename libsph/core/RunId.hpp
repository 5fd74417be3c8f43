#pragma once
// Description
//     The identity of this process's run: 16 random hex digits, drawn once. Every particle
//     file and function-object table it writes carries it (field data `runId`, a "# run"
//     line) and the application prints it, so a result can be traced to the run that made it.

#include <string>

namespace sph {

const std::string& runId();

}  // namespace sph
