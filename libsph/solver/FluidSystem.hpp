#pragma once
// Description
//     The particles of a run and what locates them: the fluid, wall and body sets of the
//     start time folder, the domain and its cell grid, the cell lists of the fluid and of
//     each solid set, the neighbour lists, the clock. It owns the operations that change
//     these as a whole (sorting the fluid into cell order, removing particles that leave,
//     the pressure from the density, the clock) and the checks and queries on them (the
//     stable time step, the state checks, fields, sets); the neighbour passes and the
//     integrators change the fields in place.

#include "case/Case.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "physics/EquationOfState.hpp"
#include "solver/FluidRates.hpp"
#include "solver/SolverSettings.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sph {

//- A symmetry plane: the axis normal to it and the position on that axis
struct SymmetryPlaneAt {
    int axis;
    Real position;
};

template <int D>
class FluidSystem {
public:
    //- What bounds the time step besides the acoustic condition (sphSchemes timeStep, nu)
    struct TimeStepLimits {
        Real forceCoefficient = 0.25, viscousCoefficient = 0.125, nu = 0;
        bool viscous = false;  // a Newtonian viscosity: the viscous condition applies
    };

    FluidSystem() = default;
    //- The start state of case c (controlDict startFrom/startTime), with h = hdx dx, and the
    //  domain: controlDict's, else the one the run started with, else the particles' box grown
    FluidSystem(const Case& c, const RunControl& control, const EquationOfState& eos, Real hdx,
                const TimeStepLimits& limits);
    //- The cell grid for a kernel support, the solid sets sorted into their cells, and room
    //  for the neighbour lists (a run the machine cannot hold is refused here)
    void buildCells(Real support);

    std::vector<ParticleSet>& sets() { return sets_; }
    const std::vector<ParticleSet>& sets() const { return sets_; }
    ParticleSet& fluid() { return sets_[fluid_]; }
    const ParticleSet& fluid() const { return sets_[fluid_]; }
    std::size_t solidCount() const { return solids_.size(); }
    ParticleSet& solid(std::size_t k) { return sets_[solids_[k]]; }
    const ParticleSet& solid(std::size_t k) const { return sets_[solids_[k]]; }
    //- The name of the start time folder
    const std::string& startName() const { return startName_; }
    Real dx() const { return dx_; }
    Real h() const { return h_; }
    const BoundBox<D>& domain() const { return domain_; }
    const std::array<bool, D>& periodic() const { return periodic_; }
    //- The symmetry planes the fluid was generated against (its particle file's attribute): none, one or two
    const std::vector<SymmetryPlaneAt>& symmetryPlanes() const { return symmetryPlanes_; }
    const CellGrid<D>& grid() const { return grid_; }
    CellList<D>& fluidCells() { return fluidCells_; }
    const CellList<D>& fluidCells() const { return fluidCells_; }
    const CellList<D>& solidCells(std::size_t k) const { return solidCells_[k]; }
    CellList<D>& solidCells(std::size_t k) { return solidCells_[k]; }
    NeighbourList<D>& neighbours() { return neighbours_; }
    //- A gas's speed of sound per fluid particle (empty for a liquid)
    const std::vector<Real>& soundSpeed() const { return soundSpeed_; }

    double time() const { return time_; }
    void setTime(double t) { time_ = t; }
    long step() const { return step_; }
    void countStep() { ++step_; }

    //- The fluid into cell order (the cell list rebuilt); a particle outside the domain is
    //  removed (leavingDomain remove: counted in the fluid's attributes removedParticles,
    //  removedMass, removedMomentum) or stops the run
    void sortIntoCells();
    //- f (components per particle) into the order of the fluid's last sort
    void permuteLikeFluid(std::vector<Real>& f, int components);
    //- The cells of positions x (n particles, wrapped) and their cell order, the fluid left
    //  in its stored order (arkode); a position outside the domain stops the run
    const std::vector<Label>& sortPositions(const Real* x, std::size_t n);
    //- p = p(rho) of the fluid; a liquid's density first held at the cavitation floor,
    //  rho >= rho(minimumPressure), so every density update meets it here; a gas's speed of sound
    void updatePressure();
    //- min of the acoustic, force and viscous conditions (and maxDeltaT); also the largest speed
    Real stableTimeStep() const;
    Real maxSpeed() const { return maxSpeed_; }
    //- Stops the run (with where and what) on a non-finite position, a density outside the
    //  limits or a speed past the limit
    void checkState() const;
    //- Fluid-fluid and fluid-solid pairs within the support in the last pass (each counted
    //  once per fluid particle that sees it)
    std::size_t pairCount() const;

    std::vector<std::string> solidNames() const;
    //- The index among the solids of a wall or body set (an error naming it if there is none)
    std::size_t solidIndex(const std::string& set) const;
    //- Components of a fluid field (error naming where, if there is no such field)
    int components(const std::string& field, const std::string& where) const;
    bool inDomain(const Vec<D>& x) const { return grid_.cellOf(x.data()) >= 0; }

private:
    void removeLeavingParticles();

    std::string startPath_;  // the start time folder, for messages
    RunControl control_;
    EquationOfState eos_;
    TimeStepLimits limits_;
    std::vector<ParticleSet> sets_;
    std::size_t fluid_ = 0;
    std::vector<std::size_t> solids_;
    std::string startName_;
    Real dx_ = 0, h_ = 0;
    BoundBox<D> domain_;
    std::array<bool, D> periodic_{};
    std::vector<SymmetryPlaneAt> symmetryPlanes_;
    CellGrid<D> grid_;
    CellList<D> fluidCells_;
    std::vector<CellList<D>> solidCells_;
    NeighbourList<D> neighbours_;
    std::vector<Real> soundSpeed_;
    std::vector<std::vector<Real>> permuteScratch_;  // permuteLikeFluid's, one per component count
    double time_ = 0;  // in double whatever Real is: a float clock would lose the step size
    long step_ = 0;
    mutable Real maxSpeed_ = 0;
};

}  // namespace sph
