#pragma once
// Description
//     An OpenFOAM-style case directory: system/ (run control and method dictionaries),
//     constant/ (properties, bodies), time folders 0/, 0.01/, ... holding the particle state
//     (one <set>.vtp per particle set) and, at the root, one <set>.pvd series per set.

#include "core/Types.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct TimeFolder {
    Real value;
    std::string name;
};

class Case {
public:
    explicit Case(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system(const std::string& name) const { return root_ / "system" / name; }
    std::filesystem::path constant(const std::string& name) const { return root_ / "constant" / name; }
    std::filesystem::path timePath(const std::string& timeName) const { return root_ / timeName; }

    //- Time folders present, sorted by time value
    std::vector<TimeFolder> times() const;

    //- A case used only to check it (sphSolve -dryRun): what would write a file in it
    //  (function-object tables, records, time folders) writes nothing
    void setCheckOnly() { checkOnly_ = true; }
    bool checkOnly() const { return checkOnly_; }

    //- Folder name of a time value: shortest form that reads back to the value at the precision
    static std::string timeName(Real t, int precision = 6);

private:
    std::filesystem::path root_;
    bool checkOnly_ = false;
};

}  // namespace sph
