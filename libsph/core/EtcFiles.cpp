#include "core/EtcFiles.hpp"

#include "core/Error.hpp"

#include <cstdlib>
#include <system_error>

namespace fs = std::filesystem;

namespace sph {

namespace {
bool isEtc(const fs::path& dir) { return fs::is_directory(dir / "caseDicts"); }
}  // namespace

fs::path etcDir() {
    if (const char* env = std::getenv("SPH_ETC"); env && *env) {
        if (!isEtc(env)) fail(std::string("SPH_ETC=") + env + " is not the suite's etc/ folder (no caseDicts/ in it)");
        return env;
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && isEtc(exe.parent_path().parent_path() / "etc")) return exe.parent_path().parent_path() / "etc";
    if (isEtc(SPH_SOURCE_ETC_DIR)) return SPH_SOURCE_ETC_DIR;
    fail(
        "cannot find the suite's etc/ folder: set SPH_ETC or source etc/bashrc (searched "
        "$SPH_ETC, <executable>/../etc and " SPH_SOURCE_ETC_DIR ")");
}

}  // namespace sph
