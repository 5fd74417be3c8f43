#pragma once
// Description
//     Command-line arguments of an application, OpenFOAM style: every application takes
//     -case DIR (default: the current folder) and -help; tools that read results add the
//     time selection -time RANGES and -latestTime (see TimeSelection).

#include "case/Case.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

struct OptionSpec {
    std::string name;  // without the leading '-'
    std::string argument;  // "" for a flag
    std::string doc;
};

class ArgList {
public:
    //- Declare the application: name, one-line synopsis, its own options
    ArgList(std::string application, std::string synopsis, std::vector<OptionSpec> options = {},
            bool timeSelection = false);

    //- Parse argv; returns false when -help was given (usage already printed)
    bool parse(int argc, char** argv);

    std::filesystem::path casePath() const;
    bool found(const std::string& option) const { return values_.count(option) > 0; }
    std::string value(const std::string& option) const;
    void printUsage(std::ostream& os) const;

    //- The time folders chosen by -time / -latestTime (all when neither was given)
    std::vector<TimeFolder> selectTimes(const Case& c) const;

private:
    std::string application_, synopsis_;
    std::vector<OptionSpec> options_;
    std::map<std::string, std::string> values_;
};

//- Times chosen by a -time specification: comma-separated values and ranges 'a:b', ':b', 'a:'
std::vector<TimeFolder> selectTimes(const std::vector<TimeFolder>& times, const std::string& spec);
//- The ranges of a -time specification, [lo, hi] each (a single value t: [t, t])
std::vector<std::pair<Real, Real>> parseTimeRanges(const std::string& spec);
//- Whether t lies in one of the ranges (to round-off of the ranges' ends)
bool inTimeRanges(const std::vector<std::pair<Real, Real>>& ranges, Real t);

}  // namespace sph
