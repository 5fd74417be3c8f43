#include "case/ArgList.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace sph {

ArgList::ArgList(std::string application, std::string synopsis, std::vector<OptionSpec> options, bool timeSelection)
    : application_(std::move(application)), synopsis_(std::move(synopsis)) {
    options_.push_back({"case", "DIR", "case directory (default: the current folder)"});
    if (timeSelection) {
        options_.push_back({"time", "RANGES", "times to process, e.g. '0.1', '0.1:0.5', ':0.2,0.7', '0.3:'"});
        options_.push_back({"latestTime", "", "process the latest time only"});
    }
    for (auto& o : options) options_.push_back(std::move(o));
    options_.push_back({"help", "", "print this usage and exit"});
}

bool ArgList::parse(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.size() < 2 || arg[0] != '-')
            fail(application_ + ": unexpected argument '" + arg + "' (options start with '-'; see -help)");
        arg.erase(0, arg[1] == '-' ? 2 : 1);
        const OptionSpec* spec = nullptr;
        std::vector<std::string> names;
        for (const auto& o : options_) {
            names.push_back("-" + o.name);
            if (o.name == arg) spec = &o;
        }
        if (!spec)
            fail(application_ + ": unknown option '-" + arg + "'; did you mean '" + closestMatch("-" + arg, names) +
                 "'? (see -help)");
        std::string value;
        if (!spec->argument.empty()) {
            if (i + 1 >= argc) fail(application_ + ": option -" + arg + " needs an argument " + spec->argument);
            value = argv[++i];
        }
        values_[arg] = value;
    }
    if (found("help")) {
        printUsage(std::cout);
        return false;
    }
    if (found("time") && found("latestTime")) fail(application_ + ": give -time or -latestTime, not both");
    return true;
}

std::filesystem::path ArgList::casePath() const { return found("case") ? value("case") : "."; }

std::string ArgList::value(const std::string& option) const {
    auto it = values_.find(option);
    return it == values_.end() ? "" : it->second;
}

void ArgList::printUsage(std::ostream& os) const {
    os << "Usage: " << application_ << " [OPTIONS]\n\n" << synopsis_ << "\n\nOptions:\n";
    for (const auto& o : options_) {
        std::string left = "  -" + o.name + (o.argument.empty() ? "" : " " + o.argument);
        if (left.size() < 22) left.resize(22, ' ');
        os << left << " " << o.doc << "\n";
    }
}

std::vector<TimeFolder> ArgList::selectTimes(const Case& c) const {
    const auto times = c.times();
    if (found("latestTime")) {
        if (times.empty()) fail(c.root().string() + ": no time folders to process");
        return {times.back()};
    }
    if (found("time")) return sph::selectTimes(times, value("time"));
    return times;
}

std::vector<std::pair<Real, Real>> parseTimeRanges(const std::string& spec) {
    auto number = [&](const std::string& s) {
        char* end = nullptr;
        const Real v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0') fail("-time '" + spec + "': '" + s + "' is not a time value");
        return v;
    };
    std::vector<std::pair<Real, Real>> ranges;
    std::stringstream items(spec);
    std::string item;
    while (std::getline(items, item, ',')) {
        const auto colon = item.find(':');
        if (colon == std::string::npos) {
            const Real t = number(item);
            ranges.emplace_back(t, t);
        } else {
            const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            ranges.emplace_back(a.empty() ? -HUGE_VAL : number(a), b.empty() ? HUGE_VAL : number(b));
        }
    }
    return ranges;
}

bool inTimeRanges(const std::vector<std::pair<Real, Real>>& ranges, Real t) {
    for (const auto& [lo, hi] : ranges) {
        Real scale = 1;
        for (const Real end : {lo, hi})
            if (std::isfinite(end)) scale = std::max(scale, std::fabs(end));
        const Real tolerance = 1e-12 * scale;
        if (t >= lo - tolerance && t <= hi + tolerance) return true;
    }
    return false;
}

std::vector<TimeFolder> selectTimes(const std::vector<TimeFolder>& times, const std::string& spec) {
    const auto ranges = parseTimeRanges(spec);
    std::vector<TimeFolder> result;
    for (const auto& t : times)
        if (inTimeRanges(ranges, t.value)) result.push_back(t);
    std::sort(result.begin(), result.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
    return result;
}

}  // namespace sph
