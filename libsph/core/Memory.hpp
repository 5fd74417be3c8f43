#pragma once
// Description
//     What the machine can give: the memory available to a new allocation (MemAvailable of
//     /proc/meminfo, or the physical memory where that is not readable; at most the
//     environment variable SPH_MEMORY_LIMIT [bytes] where set), and a size in words.

#include <cstddef>
#include <string>

namespace sph {

//- Bytes available to this process now
double availableMemoryBytes();

//- "3.2 GiB", "850 MiB"
std::string formatBytes(double bytes);

}  // namespace sph
