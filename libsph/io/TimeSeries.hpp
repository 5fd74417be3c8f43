#pragma once
// Description
//     The ParaView time series of a case: one <set>.pvd per particle set at the case root,
//     listing <time>/<set>.vtp for every time folder that holds that set. Rebuilt from the
//     folders themselves, so it always matches what is on disk; the series of a set that no
//     time folder holds any more is removed.

#include "case/Case.hpp"

#include <string>
#include <vector>

namespace sph {

//- Rewrite every <set>.pvd of the case; returns the set names found
std::vector<std::string> writeTimeSeries(const Case& c);

}  // namespace sph
