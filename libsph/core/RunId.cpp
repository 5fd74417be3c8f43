#include "core/RunId.hpp"

#include <chrono>
#include <cstdio>
#include <random>

#include <unistd.h>

namespace sph {

const std::string& runId() {
    static const std::string id = [] {
        std::random_device device;
        std::seed_seq seed{device(), device(), static_cast<unsigned>(::getpid()),
                           static_cast<unsigned>(std::chrono::system_clock::now().time_since_epoch().count())};
        std::mt19937_64 draw(seed);
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(draw()));
        return std::string(text);
    }();
    return id;
}

}  // namespace sph
