#pragma once
// Description
//     The wall and body sets' motions (constant/bodies): each solid set's prescribed or free
//     motion (bodies/BodyMotion.hpp, FreeBody.hpp; fixed where absent), moving its particles
//     rigidly each step (the translation, then the turn about the moved reference point;
//     bodies/RigidRotation.hpp), the particles' velocity and acceleration
//     V + omega x r and A + alpha x r + omega x (omega x r), the fluid's loads handed to the
//     free bodies, and their records (postProcessing/bodies/<startTime>/<body>.dat).

#include "bodies/BodyMotion.hpp"
#include "bodies/FreeBody.hpp"
#include "boundaries/SolidLoads.hpp"
#include "boundaries/SymmetryPlaneBoundary.hpp"
#include "case/Case.hpp"
#include "solver/FluidSystem.hpp"
#include "solver/SolverSettings.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace sph {

template <int D>
class RigidBodies {
public:
    //- The fluid's loads on solid set k, the moment about a reference point
    using Loads = std::function<SolidLoads<D>(std::size_t k, const Vec<D>& reference)>;

    //- The motions of constant/bodies for the solid sets of sys, their particles' velocity
    //  set; which integrators a motion works with is checked here (scheme)
    void read(const Case& c, FluidSystem<D>& sys, const SymmetryPlaneBoundary<D>& symmetry, const Vec<D>& gravity,
              const SchemeSettings& scheme);
    //- Solid set k's motion (nullptr: fixed), its free-body motion (nullptr: none)
    const BodyMotion<D>* motion(std::size_t k) const { return motions_[k].get(); }
    FreeBody<D>* freeBody(std::size_t k) const { return freeBodies_[k]; }
    //- Whether only set k's surface slides (a lid): it stays in place
    bool slides(std::size_t k) const { return motions_[k] && !motions_[k]->translates(); }
    //- Set k's acceleration, and its particles' (D per particle) when it turns, else nullptr
    const Vec<D>& acceleration(std::size_t k) const { return bodyAcceleration_[k]; }
    const Real* particleAcceleration(std::size_t k) const {
        return particleAcceleration_[k].empty() ? nullptr : particleAcceleration_[k].data();
    }

    //- Moves the moving bodies over dt from sys.time() (free ones integrated first), their
    //  cells rebuilt and their particles' velocity set at the end
    void move(FluidSystem<D>& sys, Real dt);
    //- The fluid's force and moment on each free body (on solid set k), at the current state
    void updateFreeBodyLoads(const FluidSystem<D>& sys, const Loads& loadsOn);
    void updateFreeBodyLoads(std::size_t k, const Loads& loadsOn);
    //- The free bodies' records opened (their loads computed on a fresh start) and the first row
    void startRecords(const Case& c, FluidSystem<D>& sys, const Loads& loadsOn);
    //- Keep each free body's state in its set's attributes and append its record
    void record(FluidSystem<D>& sys);

private:
    //- The symmetry plane's normal axis where one plane cuts this body (the case holds half
    //  of it), -1 where none does, -2 where two do
    static int halvedAxis(const ParticleSet& body, const SymmetryPlaneBoundary<D>& symmetry, Real dx);
    //- A moving body's particle velocity and acceleration at time t, from its motion
    void setVelocity(FluidSystem<D>& sys, std::size_t k, Real t);

    std::vector<std::unique_ptr<BodyMotion<D>>> motions_;  // per solid set (nullptr: fixed)
    std::vector<FreeBody<D>*> freeBodies_;  // per solid set: its free-body motion, in motions_
    std::vector<Vec<D>, Eigen::aligned_allocator<Vec<D>>> bodyAcceleration_;  // per solid set
    std::vector<std::vector<Real>> particleAcceleration_;  // per solid set, per particle when it turns
};

}  // namespace sph
