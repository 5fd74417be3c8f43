#include "core/Memory.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace sph {

namespace {
double machineAvailable() {
    std::ifstream meminfo("/proc/meminfo");
    for (std::string line; std::getline(meminfo, line);) {
        std::istringstream words(line);
        std::string key;
        double kib = 0;
        if (words >> key >> kib && key == "MemAvailable:") return kib * 1024.0;
    }
    return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
}
}  // namespace

double availableMemoryBytes() {
    const double machine = machineAvailable();
    if (const char* limit = std::getenv("SPH_MEMORY_LIMIT")) {  // a user's (or a test's) own ceiling [bytes]
        char* end = nullptr;
        const double bytes = std::strtod(limit, &end);
        if (end != limit && *end == '\0' && bytes > 0) return std::min(bytes, machine);
    }
    return machine;
}

std::string formatBytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
    char text[32];
    std::snprintf(text, sizeof text, bytes < 10 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
    return text;
}

}  // namespace sph
