#include "ode/ArkodeIntegrator.hpp"

#include "core/Error.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <string>

namespace sph {

struct ArkodeIntegrator::Impl {
    SUNContext context = nullptr;
    N_Vector y = nullptr, tolerances = nullptr;
    void* memory = nullptr;
    Rates rates;

    static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
        auto* self = static_cast<Impl*>(data);
        self->rates(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    }
    void check(int flag, const char* what) const {
        if (flag < 0) fail(std::string("ARKODE ") + what + " failed (flag " + std::to_string(flag) + ")");
    }
};

ArkodeIntegrator::ArkodeIntegrator(std::size_t n, const double* y0, const double* absoluteTolerances,
                                   double relativeTolerance, double t0, Rates rates)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.rates = std::move(rates);
    m.check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
    m.y = N_VNew_Serial(static_cast<sunindextype>(n), m.context);
    m.tolerances = N_VNew_Serial(static_cast<sunindextype>(n), m.context);
    if (!m.y || !m.tolerances) fail("ARKODE: cannot allocate the state vector");
    std::copy(y0, y0 + n, N_VGetArrayPointer(m.y));
    std::copy(absoluteTolerances, absoluteTolerances + n, N_VGetArrayPointer(m.tolerances));
    m.memory = ERKStepCreate(&Impl::rhs, t0, m.y, m.context);
    if (!m.memory) fail("ARKODE: ERKStepCreate failed");
    m.check(ERKStepSetUserData(m.memory, &m), "ERKStepSetUserData");
    m.check(ERKStepSVtolerances(m.memory, relativeTolerance, m.tolerances), "ERKStepSVtolerances");
    m.check(ERKStepSetMaxNumSteps(m.memory, 100000), "ERKStepSetMaxNumSteps");
}

ArkodeIntegrator::~ArkodeIntegrator() {
    Impl& m = *impl_;
    if (m.memory) ERKStepFree(&m.memory);
    if (m.y) N_VDestroy(m.y);
    if (m.tolerances) N_VDestroy(m.tolerances);
    if (m.context) SUNContext_Free(&m.context);
}

double ArkodeIntegrator::step(double tStop, double maxStep) {
    Impl& m = *impl_;
    m.check(ERKStepSetStopTime(m.memory, tStop), "ERKStepSetStopTime");
    m.check(ERKStepSetMaxStep(m.memory, maxStep), "ERKStepSetMaxStep");
    realtype t = 0;
    const int flag = ERKStepEvolve(m.memory, tStop, m.y, &t, ARK_ONE_STEP);
    if (flag < 0)
        fail("ARKODE could not advance the fluid state (flag " + std::to_string(flag) +
             "): the error test failed repeatedly; loosen arkode.relativeTolerance or use kickDriftKick");
    return t;
}

void ArkodeIntegrator::advanceTo(double t1) {
    Impl& m = *impl_;
    m.check(ERKStepSetStopTime(m.memory, t1), "ERKStepSetStopTime");
    realtype t = 0;
    const int flag = ERKStepEvolve(m.memory, t1, m.y, &t, ARK_NORMAL);
    if (flag < 0)
        fail("ARKODE could not advance a free body's motion to t = " + std::to_string(t1) + " (flag " +
             std::to_string(flag) + ")");
}

void ArkodeIntegrator::restart(double t0, const double* y0) {
    Impl& m = *impl_;
    std::copy(y0, y0 + N_VGetLength(m.y), N_VGetArrayPointer(m.y));
    m.check(ERKStepReInit(m.memory, &Impl::rhs, t0, m.y), "ERKStepReInit");
}

void ArkodeIntegrator::setFixedStep(double h) {
    impl_->check(ERKStepSetFixedStep(impl_->memory, h), "ERKStepSetFixedStep");
}

const double* ArkodeIntegrator::state() const { return N_VGetArrayPointer(impl_->y); }

long ArkodeIntegrator::steps() const {
    long n = 0;
    ERKStepGetNumSteps(impl_->memory, &n);
    return n;
}

}  // namespace sph
