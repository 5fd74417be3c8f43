#include "io/TimeFolder.hpp"

#include "core/Error.hpp"
#include "io/TimeSeries.hpp"
#include "io/VtpFile.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sph {

void writeTimeFolder(const Case& c, const std::string& timeName, double time, const std::vector<ParticleSet>& sets) {
    if (c.checkOnly()) fail("internal: a check-only (dry) run would write time folder " + timeName);
    const std::string tag = std::to_string(::getpid());
    const fs::path final = c.timePath(timeName);
    const fs::path staging = c.root() / ("." + timeName + ".writing." + tag);
    const fs::path previous = c.root() / ("." + timeName + ".previous." + tag);
    try {
        fs::create_directory(staging);
        for (const auto& set : sets) writeVtp(set, time, staging / (set.name() + ".vtp"));
        if (fs::exists(final)) fs::rename(final, previous);
        fs::rename(staging, final);
        fs::remove_all(previous);
    } catch (const fs::filesystem_error& e) {
        std::error_code ec;
        fs::remove_all(staging, ec);
        if (!fs::exists(final) && fs::exists(previous)) fs::rename(previous, final, ec);
        fail("cannot write time folder " + final.string() + ": " + e.what());
    } catch (const Error& e) {
        std::error_code ec;
        fs::remove_all(staging, ec);
        fail("cannot write time folder " + final.string() +
             " (the time folders written before it are intact): " + e.what());
    } catch (...) {
        std::error_code ec;
        fs::remove_all(staging, ec);
        throw;
    }
    writeTimeSeries(c);
}

int recoverInterruptedWrites(const Case& c) {
    int found = 0;
    if (c.checkOnly()) return 0;
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(c.root())) entries.push_back(entry.path());
    for (const auto& path : entries) {
        const std::string name = path.filename().string();
        for (const std::string kind : {".writing.", ".previous."}) {
            const auto at = name.rfind(kind);
            if (name.empty() || name[0] != '.' || at == std::string::npos || at < 2) continue;
            const std::string pid = name.substr(at + kind.size()), timeName = name.substr(1, at - 1);
            if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
            if (::kill(static_cast<pid_t>(std::stol(pid)), 0) == 0 || errno != ESRCH)
                continue;  // its writer still runs
            ++found;
            std::error_code ec;
            if (kind == ".previous." && !fs::exists(c.timePath(timeName)))
                fs::rename(path, c.timePath(timeName), ec);
            else
                fs::remove_all(path, ec);
            if (ec) fail("cannot tidy " + path.string() + " (left by an interrupted write): " + ec.message());
        }
    }
    if (found) writeTimeSeries(c);
    return found;
}

std::vector<ParticleSet> readTimeFolder(const Case& c, const std::string& timeName, double* time) {
    const fs::path folder = c.timePath(timeName);
    if (!fs::is_directory(folder)) fail("no time folder " + folder.string());
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.path().extension() == ".vtp") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) fail(folder.string() + " holds no particle sets (.vtp)");
    std::vector<ParticleSet> sets;
    for (const auto& f : files) sets.push_back(readVtp(f, time));
    return sets;
}

}  // namespace sph
