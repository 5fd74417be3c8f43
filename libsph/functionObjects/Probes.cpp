#include "functionObjects/Probes.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <cmath>
#include <filesystem>

namespace sph {

template <int D>
Probes<D>::Probes(const Dictionary& dict, const Case& c, const std::string& startTimeName,
                  const SimulationState<D>& state) {
    const std::string name = dict.word("name");
    for (const auto& f : dict.wordList("fields")) {
        fields_.push_back(f);
        components_.push_back(state.components(f, dict.where("fields")));
    }
    points_ = dict.vectorList<D>("points");
    for (std::size_t k = 0; k < points_.size(); ++k)
        if (!state.inDomain(points_[k]))
            dict.error("points", "point " + std::to_string(k) + " lies outside the domain of the particles");
    schedule_ = SampleSchedule(dict.has("writeInterval") ? dict.scalar("writeInterval") : 0);
    out_ = openFunctionObjectFile(c, name, startTimeName);
    for (std::size_t k = 0; k < points_.size(); ++k) {
        out_ << "# Probe " << k << " (";
        for (int d = 0; d < D; ++d) out_ << (d ? " " : "") << points_[k][d];
        out_ << ")\n";
    }
    out_ << "# Time";
    const char* axes = "xyz";
    for (std::size_t k = 0; k < points_.size(); ++k)
        for (std::size_t f = 0; f < fields_.size(); ++f)
            for (int comp = 0; comp < components_[f]; ++comp)
                out_ << "  " << fields_[f] << (components_[f] > 1 ? std::string("_") + axes[comp] : "") << "(" << k
                     << ")";
    out_ << "\n";
}

template <int D>
void Probes<D>::execute(const SimulationState<D>& state) {
    const Real t = state.time();
    if (!schedule_.due(t)) return;
    out_ << t;
    for (const auto& p : points_)
        for (std::size_t f = 0; f < fields_.size(); ++f)
            for (int comp = 0; comp < components_[f]; ++comp) out_ << "  " << state.interpolate(fields_[f], comp, p);
    out_ << "\n";
    out_.flush();
}

template class Probes<1>;
template class Probes<2>;
template class Probes<3>;

const AddFunctionObject<Probes> added("probes");

}  // namespace sph
