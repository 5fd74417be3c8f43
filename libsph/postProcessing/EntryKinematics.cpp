#include "postProcessing/EntryKinematics.hpp"

#include "bodies/BodyMotion.hpp"
#include "core/Error.hpp"
#include "core/FormatPoint.hpp"
#include "dictionary/Dictionary.hpp"
#include "postProcessing/FunctionObjectData.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

EntryKinematics::EntryKinematics(std::string type, std::vector<Real> time, std::vector<Real> speed,
                                 std::vector<Real> acceleration, std::vector<Real> depth, bool constant,
                                 const std::string& source)
    : type_(std::move(type)),
      time_(std::move(time)),
      speed_(std::move(speed)),
      acceleration_(std::move(acceleration)),
      depth_(std::move(depth)),
      constant_(constant) {
    if (time_.size() < 2) fail(source + ": fewer than two samples of the body's motion");
    std::size_t k = 0;
    while (k < depth_.size() && depth_[k] < 0) ++k;
    if (k == depth_.size())
        fail(source + ": the body does not reach the calm free surface by t = " + formatNumber(time_.back()) +
             " s (its lowest point stays " + formatNumber(-depth_.back()) +
             " m above it): check its shape in system/sphGenerateDict and its motion in constant/bodies");
    firstContact_ = k == 0 ? time_[0] - depth_[0] / speed_[0]
                           : time_[k - 1] + (time_[k] - time_[k - 1]) * (-depth_[k - 1]) / (depth_[k] - depth_[k - 1]);
    if (!(this->speed(firstContact_) > 0))
        fail(source + ": the body is not moving down at first contact (t = " + formatNumber(firstContact_) +
             " s, downward speed " + formatNumber(this->speed(firstContact_)) +
             " m/s): check its motion in constant/bodies and its place in system/sphGenerateDict");
}

Real EntryKinematics::linear(const std::vector<Real>& time, const std::vector<Real>& f, Real t) {
    // the end segments extended
    const std::size_t k =
        std::clamp<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin(), 1, time.size() - 1);
    const Real w = (t - time[k - 1]) / (time[k] - time[k - 1]);
    return f[k - 1] + w * (f[k] - f[k - 1]);
}

namespace {

//- The velocity in words, [vx, vy(, vz)]
template <int D>
std::string vectorText(const Vec<D>& v) {
    std::string s = "[";
    for (int d = 0; d < D; ++d) s += (d ? ", " : "") + std::to_string(v[d]);
    return s + "]";
}

//- Whether v has a sideways part (any component but the vertical, the last)
template <int D>
bool sideways(const Vec<D>& v, Real tolerance) {
    for (int d = 0; d + 1 < D; ++d)
        if (std::fabs(v[d]) > tolerance) return true;
    return false;
}

}  // namespace

template <int D>
EntryKinematics EntryKinematics::read(const Case& c, const std::string& body, Real gap, Real endTime,
                                      bool latestRunOnly) {
    constexpr int up = D - 1;
    const std::string file = c.constant("bodies").string();
    const Dictionary bodies = Dictionary::read(c.constant("bodies"), "bodies");
    for (const Dictionary& b : bodies.list("bodies")) {
        if (b.word("name") != body) continue;
        const Dictionary motion = b.subDict("motion");
        const std::string type = motion.word("type");
        const std::string what = file + ": body '" + body + "': sphSlamLoads reports on vertical entries";
        if (type == "free") {
            if (D != 2) motion.error("type", "sphSlamLoads reports on free bodies in 2D so far");
            const Vec<2> c0 = motion.vector<2>("centreOfMass");
            const FunctionObjectData record = FunctionObjectData::read(c, "bodies", latestRunOnly, body);
            const std::size_t cy = record.column("c_y"), vx = record.column("v_x"), vy = record.column("v_y"),
                              theta = record.column("theta");
            std::vector<Real> t, speed, depth;
            for (const auto& row : record.rows) {
                if (row[theta] != 0 || row[vx] != 0)
                    fail(what + " without turning or sideways motion (free body's freeMotion [y]); " + record.source +
                         " at t = " + std::to_string(row[0]) + " s has v_x = " + std::to_string(row[vx]) +
                         ", theta = " + std::to_string(row[theta]));
                t.push_back(row[0]);
                speed.push_back(-row[vy]);
                depth.push_back(-gap - (row[cy] - c0.y()));
            }
            if (t.size() < 2 || !(t.back() > t.front()))
                fail(record.source + ": fewer than two samples of the body's motion");
            // dV/dt: not the record's acceleration, which carries the fluid force's step-to-step
            // noise (that of the pressure field), but the speed's slope over +-1/40 of the record
            const Real span = (t.back() - t.front()) / 40;
            std::vector<Real> acceleration(t.size());
            for (std::size_t k = 0; k < t.size(); ++k) {
                const Real a = std::max(t.front(), t[k] - span), b = std::min(t.back(), t[k] + span);
                acceleration[k] = (linear(t, speed, b) - linear(t, speed, a)) / (b - a);
            }
            return EntryKinematics(type, t, speed, acceleration, depth, false, record.source);
        }
        if (type != "constantVelocity" && type != "velocityTable" && type != "sinusoidal")
            motion.error("type",
                         "sphSlamLoads reports on bodies that enter the water (constantVelocity, "
                         "velocityTable, sinusoidal, free), not '" +
                             type + "'");
        if (motion.has("rotation")) motion.error("rotation", "sphSlamLoads reports on bodies in translation");
        const auto m = makeBodyMotion<D>(motion);
        if (type == "constantVelocity") {
            const Vec<D> v = m->velocity(0);
            if (sideways<D>(v, 0))
                motion.error("velocity", std::string("sphSlamLoads reports on vertical entries (velocity ") +
                                             (D == 2 ? "[0, -V]" : "[0, 0, -V]") + ", V > 0); the velocity is " +
                                             vectorText<D>(v));
            const Real V = -v[up], end = std::max<Real>(endTime, 1);
            return EntryKinematics(type, {0, end}, {V, V}, {0, 0}, {-gap, V * end - gap}, true, file);
        }
        const int intervals = 4000;
        std::vector<Real> t{0}, speed{-m->velocity(0)[up]}, acceleration{-m->acceleration(0)[up]}, depth{-gap};
        for (int k = 1; k <= intervals; ++k) {
            const Real t1 = endTime * k / intervals;
            const Vec<D> v = m->velocity(t1);
            if (sideways<D>(v, 1e-12 * std::max<Real>(1, v.norm())))
                fail(what + " (no sideways motion); its velocity at t = " + std::to_string(t1) + " s is " +
                     vectorText<D>(v));
            depth.push_back(depth.back() - m->displacement(t.back(), t1)[up]);
            t.push_back(t1);
            speed.push_back(-v[up]);
            acceleration.push_back(-m->acceleration(t1)[up]);
        }
        return EntryKinematics(type, t, speed, acceleration, depth, false, file);
    }
    bodies.error("bodies", "no motion for body '" + body + "': sphSlamLoads needs how it enters the water");
}

template EntryKinematics EntryKinematics::read<2>(const Case&, const std::string&, Real, Real, bool);
template EntryKinematics EntryKinematics::read<3>(const Case&, const std::string&, Real, Real, bool);

}  // namespace sph
