#include "functionObjects/SurfacePressure.hpp"

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
SurfacePressure<D>::SurfacePressure(const Dictionary& dict, const Case& c, const std::string& startTimeName,
                                    const SimulationState<D>& state) {
    const std::string name = dict.word("name");
    body_ = dict.word("body");
    checkSolidSet(dict, "body", body_, state.solidNames());
    sensors_ = dict.vectorList<D>("points");
    for (const Dictionary& line : dict.list("lines")) {
        const Vec<D> from = line.vector<D>("from"), to = line.vector<D>("to");
        const long n = line.integer("n");
        if ((to - from).norm() == 0) line.error("to", "the line has zero length (to = from)");
        for (long k = 0; k < n; ++k) sensors_.push_back(from + (to - from) * (Real(k) / Real(n - 1)));
    }
    for (const Dictionary& arc : dict.list("arcs")) {
        if (D != 2) arc.error("centre", "arcs of sensors are 2D; this case is " + std::to_string(D) + "D");
        const Vec<D> centre = arc.vector<D>("centre");
        const Real r = arc.scalar("radius"), a0 = arc.scalar("from") * M_PI / 180, a1 = arc.scalar("to") * M_PI / 180;
        const long n = arc.integer("n");
        for (long k = 0; k < n; ++k) {
            const Real a = a0 + (a1 - a0) * Real(k) / Real(n - 1);
            Vec<D> x = centre;
            x[0] += r * std::cos(a);
            if constexpr (D > 1) x[1] += r * std::sin(a);
            sensors_.push_back(x);
        }
    }
    if (sensors_.empty()) dict.error("points", "no sensors: give points, lines or arcs");
    const auto frame = state.bodyFrame(body_);
    for (std::size_t k = 0; k < sensors_.size(); ++k)
        if (!state.inDomain(frame(sensors_[k])))
            dict.error("points", "sensor " + std::to_string(k) + " lies outside the domain of the particles");
    wetThreshold_ = dict.scalar("wetThreshold");
    schedule_ = SampleSchedule(dict.has("writeInterval") ? dict.scalar("writeInterval") : 0);
    out_ = openFunctionObjectFile(c, name, startTimeName);
    const char* axes = "xyz";
    out_
        << "# Surface pressure on '" << body_ << "': " << sensors_.size()
        << " sensors moving with it; sensor k is at its position below moved with the body: plus the displacement, "
           "then turned by the orientation (2D: angle [rad]; 3D: quaternion w x y z) about the body's reference point\n"
        << "# p(k) [Pa] extrapolated from the fluid; wet(k) = 1 where the fluid's kernel sum reaches " << wetThreshold_
        << " (else 0, and p = 0)\n";
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
        out_ << "# Sensor " << k << " (";
        for (int d = 0; d < D; ++d) out_ << (d ? " " : "") << sensors_[k][d];
        out_ << ")\n";
    }
    out_ << "# Time";
    for (int d = 0; d < D; ++d) out_ << "  displacement_" << axes[d];
    if (D == 2) out_ << "  orientation";
    if (D == 3) out_ << "  orientation_w  orientation_x  orientation_y  orientation_z";
    for (std::size_t k = 0; k < sensors_.size(); ++k) out_ << "  p(" << k << ")  wet(" << k << ")";
    out_ << "\n";
}

template <int D>
void SurfacePressure<D>::execute(const SimulationState<D>& state) {
    const Real t = state.time();
    if (!schedule_.due(t)) return;
    const auto frame = state.bodyFrame(body_);
    out_ << t;
    for (int d = 0; d < D; ++d) out_ << "  " << frame.moved[d];
    if (D > 1)
        for (const Real q : frame.orientation) out_ << "  " << q;
    for (const Vec<D>& x : sensors_) {
        const auto sample = state.sampleSurface(body_, frame(x));
        const bool wet = sample.kernelSum >= wetThreshold_;
        out_ << "  " << (wet ? sample.pressure : 0.0) << "  " << (wet ? 1 : 0);
    }
    out_ << "\n";
    out_.flush();
}

template class SurfacePressure<1>;
template class SurfacePressure<2>;
template class SurfacePressure<3>;

const AddFunctionObject<SurfacePressure> added("surfacePressure");

}  // namespace sph
