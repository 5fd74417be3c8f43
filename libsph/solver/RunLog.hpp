#pragma once
// Description
//     What a run reports as it goes: a line every logInterval steps, at each write and at the
//     end (on a terminal a progress bar redrawn twice a second instead), with the time, the
//     step, the largest speed, the particle-steps per second and the time left; at the end the
//     steps, wall time and rate, and the wall-clock time spent in each phase of the step.

#include "core/Types.hpp"

#include <chrono>
#include <cstddef>
#include <string>

namespace sph {

class RunLog {
public:
    //- Wall-clock seconds spent in each phase of the step
    struct PhaseTimes {
        double sort = 0, densityRate = 0, wallPressure = 0, acceleration = 0, update = 0;
        //- A step's phases from its clock readings: t0 start, t1 after the move, t2 after the
        //  sort, t3 after the density pass and update, t4 after the acceleration pass, now the end
        //  (the acceleration pass books its own wall-pressure and acceleration times)
        void addStep(double t0, double t1, double t2, double t3, double t4, double now) {
            update += (t1 - t0) + (now - t4);
            sort += t2 - t1;
            densityRate += t3 - t2;
        }
    };

    //- A run from startTime to endTime, its first step firstStep; terminal: the progress bar
    //  (the clock and the particle-steps start now; the phase times go on)
    void start(double startTime, double endTime, long firstStep, long logInterval, int timePrecision, bool terminal);
    //- After a step of dt with `particles` fluid particles, at time (step), written (the time
    //  folder just written) or done: its line, when due
    void afterStep(double time, Real dt, long step, Real maxSpeed, std::size_t particles, bool written, bool done);
    //- The end's summary: steps, wall time, particle-steps per second (as the steps counted
    //  them, so with particles removed on the way too), and the phase times
    void end(long step) const;
    double seconds() const;

    PhaseTimes times;

private:
    double startTime_ = 0, endTime_ = 1;
    long firstStep_ = 0, logInterval_ = 200;
    int timePrecision_ = 6;
    bool terminal_ = false;
    double nextBar_ = 0, particleSteps_ = 0;
    std::chrono::steady_clock::time_point wallStart_ = std::chrono::steady_clock::now();
};

}  // namespace sph
