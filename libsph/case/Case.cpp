#include "case/Case.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fs = std::filesystem;

namespace sph {

Case::Case(fs::path root) : root_(std::move(root)) {
    if (!fs::is_directory(root_)) fail("case directory " + root_.string() + " does not exist");
    if (!fs::is_directory(root_ / "system"))
        fail(root_.string() + " is not a case directory: it has no system/ folder");
}

std::vector<TimeFolder> Case::times() const {
    std::vector<TimeFolder> result;
    for (const auto& entry : fs::directory_iterator(root_)) {
        if (!entry.is_directory()) continue;
        const std::string name = entry.path().filename().string();
        char* end = nullptr;
        const Real value = std::strtod(name.c_str(), &end);
        if (name.empty() || *end != '\0' || !(name[0] == '-' || (name[0] >= '0' && name[0] <= '9'))) continue;
        result.push_back({value, name});
    }
    std::sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    return result;
}

std::string Case::timeName(Real t, int precision) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, t);
    return buffer;
}

}  // namespace sph
