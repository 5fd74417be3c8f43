#include "functionObjects/FunctionObject.hpp"

#include "dictionary/Dictionary.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace sph {

bool SampleSchedule::due(Real t) {
    if (interval_ <= 0) return true;
    if (next_ < 0) next_ = std::floor(t / interval_ + 1e-9) * interval_;
    if (t < next_ - 1e-9 * interval_) return false;
    while (next_ <= t + 1e-9 * interval_) next_ += interval_;
    return true;
}

void checkSolidSet(const Dictionary& entry, const std::string& key, const std::string& set,
                   const std::vector<std::string>& solids) {
    if (std::find(solids.begin(), solids.end(), set) != solids.end()) return;
    entry.error(key, "no wall or body set '" + set + "'" +
                         (solids.empty() ? std::string(" (the case has none)")
                                         : "; did you mean '" + closestMatch(set, solids) + "'?"));
}

TableFile openFunctionObjectFile(const Case& c, const std::string& name, const std::string& startTimeName) {
    TableFile out = openTable(c, c.root() / "postProcessing" / name / startTimeName / (name + ".dat"));
    out.precision(10);
    return out;
}

template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Case& c, const std::string& startTimeName,
                                                                    const SimulationState<D>& state) {
    const Dictionary control = Dictionary::read(c.system("controlDict"), "controlDict");
    std::vector<std::unique_ptr<FunctionObject<D>>> objects;
    std::set<std::string> names;
    for (const Dictionary& entry : control.list("functions")) {
        if (!names.insert(entry.word("name")).second)
            entry.error("name", "two function objects are named '" + entry.word("name") + "'");
        objects.push_back(FunctionObjectSelector<D>::New(entry, "type", entry, c, startTimeName, state));
    }
    return objects;
}

template std::vector<std::unique_ptr<FunctionObject<1>>> makeFunctionObjects<1>(const Case&, const std::string&,
                                                                                const SimulationState<1>&);
template std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects<2>(const Case&, const std::string&,
                                                                                const SimulationState<2>&);
template std::vector<std::unique_ptr<FunctionObject<3>>> makeFunctionObjects<3>(const Case&, const std::string&,
                                                                                const SimulationState<3>&);

}  // namespace sph
