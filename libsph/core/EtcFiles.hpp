#pragma once
// Description
//     Locates the suite's etc/ folder (default dictionaries, schemas, run functions).
//     Search order: $SPH_ETC, then <executable>/../etc, then the source tree's etc/.

#include <filesystem>

namespace sph {

//- The etc/ folder; throws an Error naming what was searched when none is found
std::filesystem::path etcDir();

}  // namespace sph
