#include "bodies/BodyMotion.hpp"

#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {

template <int D>
class ConstantVelocity : public BodyMotion<D> {
public:
    explicit ConstantVelocity(const Vec<D>& v) : v_(v) {}
    Vec<D> velocity(Real) const override { return v_; }
    Vec<D> acceleration(Real) const override { return Vec<D>::Zero(); }

private:
    Vec<D> v_;
};

template <int D>
class SurfaceVelocity : public BodyMotion<D> {
public:
    SurfaceVelocity(const Vec<D>& v, const Vec<D>& lo, const Vec<D>& hi) : v_(v), lo_(lo), hi_(hi) {}
    Vec<D> velocity(Real) const override { return v_; }
    Vec<D> acceleration(Real) const override { return Vec<D>::Zero(); }
    Vec<D> displacement(Real, Real) const override { return Vec<D>::Zero(); }
    bool translates() const override { return false; }
    Vec<D> velocityAt(const Vec<D>& x, Real) const override {
        for (int d = 0; d < D; ++d)
            if (x[d] < lo_[d] || x[d] > hi_[d]) return Vec<D>::Zero();
        return v_;
    }

private:
    Vec<D> v_, lo_, hi_;
};

template <int D>
class VelocityTable : public BodyMotion<D> {
public:
    VelocityTable(std::vector<Real> t, std::vector<Vec<D>> v) : t_(std::move(t)), v_(std::move(v)) {}
    Vec<D> velocity(Real t) const override {
        if (t <= t_.front()) return v_.front();
        if (t >= t_.back()) return v_.back();
        const std::size_t k = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin();  // t_[k-1] <= t < t_[k]
        const Real w = (t - t_[k - 1]) / (t_[k] - t_[k - 1]);
        return (1 - w) * v_[k - 1] + w * v_[k];
    }
    Vec<D> acceleration(Real t) const override {
        if (t < t_.front() || t >= t_.back()) return Vec<D>::Zero();
        const std::size_t k = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin();
        return (v_[k] - v_[k - 1]) / (t_[k] - t_[k - 1]);
    }

private:
    std::vector<Real> t_;
    std::vector<Vec<D>> v_;
};

template <int D>
class Sinusoidal : public BodyMotion<D> {
public:
    Sinusoidal(const Vec<D>& amplitude, Real frequency, Real phase)
        : a_(amplitude), omega_(2 * M_PI * frequency), phase_(phase) {}
    Vec<D> velocity(Real t) const override { return omega_ * std::cos(omega_ * t + phase_) * a_; }
    Vec<D> acceleration(Real t) const override { return -omega_ * omega_ * std::sin(omega_ * t + phase_) * a_; }
    Vec<D> displacement(Real t0, Real t1) const override {
        return (std::sin(omega_ * t1 + phase_) - std::sin(omega_ * t0 + phase_)) * a_;
    }

private:
    Vec<D> a_;
    Real omega_, phase_;
};

class ConstantRate : public AngularMotion {
public:
    explicit ConstantRate(Real rate) : rate_(rate) {}
    Real rate(Real) const override { return rate_; }
    Real acceleration(Real) const override { return 0; }
    Real angle(Real t0, Real t1) const override { return (t1 - t0) * rate_; }

private:
    Real rate_;
};

class SinusoidalTurn : public AngularMotion {
public:
    SinusoidalTurn(Real amplitude, Real frequency, Real phase)
        : a_(amplitude), omega_(2 * M_PI * frequency), phase_(phase) {}
    Real rate(Real t) const override { return a_ * omega_ * std::cos(omega_ * t + phase_); }
    Real acceleration(Real t) const override { return -a_ * omega_ * omega_ * std::sin(omega_ * t + phase_); }
    Real angle(Real t0, Real t1) const override {
        return a_ * (std::sin(omega_ * t1 + phase_) - std::sin(omega_ * t0 + phase_));
    }

private:
    Real a_, omega_, phase_;
};

//- The prescribed translations, registered for each dimension
template <int D>
struct PrescribedMotions {
    using S = BodyMotionSelector<D>;
    using Context = const BodyMotionContext<D>&;
    PrescribedMotions() {
        typename S::Register("fixed", [](const Dictionary&, Context) { return std::unique_ptr<BodyMotion<D>>(); });
        typename S::Register("constantVelocity",
                             [](const Dictionary& motion, Context) -> std::unique_ptr<BodyMotion<D>> {
                                 return std::make_unique<ConstantVelocity<D>>(motion.vector<D>("velocity"));
                             });
        typename S::Register("surfaceVelocity",
                             [](const Dictionary& motion, Context) -> std::unique_ptr<BodyMotion<D>> {
                                 Vec<D> lo = Vec<D>::Constant(-HUGE_VAL), hi = Vec<D>::Constant(HUGE_VAL);
                                 if (motion.has("slidingPart")) {
                                     const Dictionary part = motion.subDict("slidingPart");
                                     lo = part.vector<D>("min"), hi = part.vector<D>("max");
                                 }
                                 return std::make_unique<SurfaceVelocity<D>>(motion.vector<D>("velocity"), lo, hi);
                             });
        typename S::Register("velocityTable", [](const Dictionary& motion, Context) -> std::unique_ptr<BodyMotion<D>> {
            const std::vector<Real> t = motion.scalarList("times");
            const std::vector<Vec<D>> v = motion.vectorList<D>("velocities");
            if (t.empty()) motion.error("times", "expected at least one time");
            if (v.size() != t.size())
                motion.error("velocities", "expected one velocity per time (" + std::to_string(t.size()) + "), found " +
                                               std::to_string(v.size()));
            for (std::size_t k = 1; k < t.size(); ++k)
                if (!(t[k] > t[k - 1]))
                    motion.error("times", "the times must increase (row " + std::to_string(k) + ")");
            return std::make_unique<VelocityTable<D>>(t, v);
        });
        typename S::Register("sinusoidal", [](const Dictionary& motion, Context) -> std::unique_ptr<BodyMotion<D>> {
            return std::make_unique<Sinusoidal<D>>(motion.vector<D>("amplitude"), motion.scalar("frequency"),
                                                   motion.scalar("phase") * M_PI / 180);
        });
    }
};
//- The prescribed turns (angles and rates in degrees in the dictionary)
const AngularMotionSelector::Register constantRate("constantRate",
                                                   [](const Dictionary& turn) -> std::unique_ptr<AngularMotion> {
                                                       return std::make_unique<ConstantRate>(turn.scalar("rate") *
                                                                                             M_PI / 180);
                                                   });
const AngularMotionSelector::Register sinusoidalTurn("sinusoidal",
                                                     [](const Dictionary& turn) -> std::unique_ptr<AngularMotion> {
                                                         const Real degree = M_PI / 180;
                                                         return std::make_unique<SinusoidalTurn>(
                                                             turn.scalar("amplitude") * degree,
                                                             turn.scalar("frequency"), turn.scalar("phase") * degree);
                                                     });

const PrescribedMotions<1> prescribed1;
const PrescribedMotions<2> prescribed2;
const PrescribedMotions<3> prescribed3;

}  // namespace

template <int D>
std::unique_ptr<BodyMotion<D>> makeBodyMotion(const Dictionary& motion, const BodyMotionContext<D>& context) {
    std::unique_ptr<BodyMotion<D>> m = BodyMotionSelector<D>::New(motion, "type", motion, context);
    if (!m || !motion.has("rotation")) return m;
    const Dictionary turn = motion.subDict("rotation");
    if (D == 1) motion.error("rotation", "a 1D body cannot turn");
    if (D == 2 && turn.has("axis")) turn.error("axis", "2D bodies turn about z: remove the axis");
    if (D == 3) {
        if (!turn.has("axis")) turn.error("axis", "a 3D body turns about an axis: give it, e.g. axis: [1, 0, 0]");
        const Vec<3> axis = turn.vector<3>("axis");
        if (!(axis.norm() > 0)) turn.error("axis", "expected a non-zero vector");
        m->rotationAxis = axis.normalized();
    }
    m->rotation = AngularMotionSelector::New(turn, "type", turn);
    return m;
}

template std::unique_ptr<BodyMotion<1>> makeBodyMotion<1>(const Dictionary&, const BodyMotionContext<1>&);
template std::unique_ptr<BodyMotion<2>> makeBodyMotion<2>(const Dictionary&, const BodyMotionContext<2>&);
template std::unique_ptr<BodyMotion<3>> makeBodyMotion<3>(const Dictionary&, const BodyMotionContext<3>&);

}  // namespace sph
