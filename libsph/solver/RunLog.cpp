#include "solver/RunLog.hpp"

#include "case/Case.hpp"

#include <algorithm>
#include <cstdio>

namespace sph {

void RunLog::start(double startTime, double endTime, long firstStep, long logInterval, int timePrecision,
                   bool terminal) {
    startTime_ = startTime, endTime_ = endTime, firstStep_ = firstStep, logInterval_ = logInterval;
    timePrecision_ = timePrecision, terminal_ = terminal;
    nextBar_ = 0, particleSteps_ = 0;
    wallStart_ = std::chrono::steady_clock::now();
}

double RunLog::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
}

void RunLog::afterStep(double time, Real dt, long step, Real maxSpeed, std::size_t particles, bool written, bool done) {
    particleSteps_ += static_cast<double>(particles);
    if (!(step % logInterval_ == 0 || written || done || (terminal_ && seconds() > nextBar_))) return;
    const double elapsed = seconds();
    const double rate = particleSteps_ / std::max<double>(elapsed, 1e-9);
    const double eta = elapsed * (endTime_ - time) / std::max<double>(time - startTime_, 1e-30);
    if (terminal_) {  // one line, redrawn: a progress bar
        const int width = 30, filled = static_cast<int>(width * (time - startTime_) / (endTime_ - startTime_));
        std::printf("\r[%s%s] %3.0f%%  Time = %-10.6g step %-8ld %.3g particle-steps/s  ETA %.0f s   ",
                    std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                    100.0 * (time - startTime_) / (endTime_ - startTime_), time, step, rate, eta);
        if (written) std::printf("\n  written %s\n", Case::timeName(time, timePrecision_).c_str());
        nextBar_ = elapsed + 0.5;
    } else {
        std::printf(
            "Time = %-10.6g dt = %.3e  step %-8ld |v|max %-9.3g %.3g particle-steps/s  elapsed %.1f s  ETA %.0f s%s\n",
            time, dt, step, maxSpeed, rate, elapsed, eta, written ? "  (written)" : "");
    }
    std::fflush(stdout);
}

void RunLog::end(long step) const {
    std::printf("\nEnd: %ld steps, %.1f s wall time, %.3g particle-steps/s\n", step - firstStep_, seconds(),
                particleSteps_ / std::max<double>(seconds(), 1e-9));
}

}  // namespace sph
