#include "functionObjects/Forces.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sph {

template <int D>
Forces<D>::Forces(const Dictionary& dict, const Case& c, const std::string& startTimeName,
                  const SimulationState<D>& state) {
    const std::string name = dict.word("name");
    const auto all = state.solidNames();
    sets_ = dict.wordList("sets");
    if (sets_.empty()) sets_ = all;
    for (const auto& s : sets_) checkSolidSet(dict, "sets", s, all);
    schedule_ = SampleSchedule(dict.has("writeInterval") ? dict.scalar("writeInterval") : 0);
    out_ = openFunctionObjectFile(c, name, startTimeName);
    const char* axes = "xyz";
    out_ << "# Force and moment of the fluid on each set: pressure part Fp, viscous part Fv, moment M about its "
            "referencePoint\n# Time";
    for (const auto& s : sets_) {
        for (int d = 0; d < D; ++d) out_ << "  " << s << ":Fp_" << axes[d];
        for (int d = 0; d < D; ++d) out_ << "  " << s << ":Fv_" << axes[d];
        if (D == 3)
            for (int d = 0; d < 3; ++d) out_ << "  " << s << ":M_" << axes[d];
        else
            out_ << "  " << s << ":M_z";
    }
    out_ << "\n";
}

template <int D>
void Forces<D>::execute(const SimulationState<D>& state) {
    const Real t = state.time();
    if (!schedule_.due(t)) return;
    out_ << t;
    for (const auto& s : sets_) {
        const SolidLoads<D> loads = state.solidLoads(s);
        for (int d = 0; d < D; ++d) out_ << "  " << loads.pressureForce[d];
        for (int d = 0; d < D; ++d) out_ << "  " << loads.viscousForce[d];
        for (int d = 0; d < loads.moment.size(); ++d) out_ << "  " << loads.moment[d];
    }
    out_ << "\n";
    out_.flush();
}

template class Forces<1>;
template class Forces<2>;
template class Forces<3>;

const AddFunctionObject<Forces> added("forces");

}  // namespace sph
