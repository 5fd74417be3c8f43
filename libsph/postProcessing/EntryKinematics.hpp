#pragma once
// Description
//     How a body enters calm water, as sphSlamLoads needs it (2D: along -y; 3D: along -z;
//     free bodies in 2D only so far): its downward speed V(t) and
//     the depth zeta(t) of its lowest point below the calm free surface, from its motion in
//     constant/bodies (the body generated at t = 0 where sphGenerateDict puts it):
//       constantVelocity           V constant, zeta = V t - gap (gap: lowest point above the
//                                  surface at t = 0)
//       velocityTable, sinusoidal  the prescribed motion, its displacement summed over 4000
//                                  intervals of the recorded time
//       free                       the body's record postProcessing/bodies/<startTime>/<body>.dat
//                                  (sphSolve), linear between its samples
//     with dV/dt from the motion (for a free body the slope of its recorded speed over +-1/40 of
//     the record: its recorded acceleration has the fluid force's step-to-step noise).
//     First contact t0 is where zeta first reaches 0. For a body at constant velocity the
//     slamming coefficients are the classical ones (V tau = zeta); otherwise sphSlamLoads uses
//     the instantaneous V(t) and zeta(t) in their place. Bodies that move sideways or turn are
//     refused.

#include "case/Case.hpp"
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace sph {

class EntryKinematics {
public:
    //- The entry of `body` whose lowest point is `gap` above the calm surface at t = 0, over
    //  [0, endTime]; latestRunOnly: a free body's record of the last run only
    template <int D = 2>
    static EntryKinematics read(const Case& c, const std::string& body, Real gap, Real endTime, bool latestRunOnly);

    Real speed(Real t) const { return linear(time_, speed_, t); }
    Real depth(Real t) const { return linear(time_, depth_, t); }
    //- dV/dt, the rate of the downward speed (negative: decelerating)
    Real acceleration(Real t) const { return linear(time_, acceleration_, t); }
    Real firstContact() const { return firstContact_; }
    bool constantSpeed() const { return constant_; }
    const std::string& motionType() const { return type_; }
    //- From tabulated samples (times increasing, the depth increasing to cross 0 once)
    EntryKinematics(std::string type, std::vector<Real> time, std::vector<Real> speed, std::vector<Real> acceleration,
                    std::vector<Real> depth, bool constant, const std::string& source);

private:
    //- f at t, linear between samples (and beyond the ends)
    static Real linear(const std::vector<Real>& time, const std::vector<Real>& f, Real t);
    std::string type_;
    std::vector<Real> time_, speed_, acceleration_, depth_;
    bool constant_;
    Real firstContact_ = 0;
};

}  // namespace sph
