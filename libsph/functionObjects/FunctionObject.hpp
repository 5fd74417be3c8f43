#pragma once
// Description
//     Function objects: what a run computes and writes besides the time folders, listed in
//     system/controlDict `functions:`, each chosen by its `type`. Each writes to
//     postProcessing/<name>/<startTime>/, so a restarted run opens a new folder instead of
//     overwriting. Adding one: a class derived from FunctionObject<D> in its own file that
//     registers its type name there (AddFunctionObject), and its keys in the schema.

#include "case/Case.hpp"
#include "bodies/RigidRotation.hpp"
#include "boundaries/SolidLoads.hpp"
#include "dictionary/Selector.hpp"
#include "core/Types.hpp"
#include "io/TableFile.hpp"

#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

//- What a function object may ask of the running simulation
template <int D>
class SimulationState {
public:
    virtual ~SimulationState() = default;
    virtual double time() const = 0;
    //- Shepard-normalised kernel interpolation of a fluid field component at x:
    //  sum_j f_j W_j V_j / sum_j W_j V_j; NaN where no fluid particle is within the support
    virtual Real interpolate(const std::string& field, int component, const Vec<D>& x) const = 0;
    //- Components of a fluid field (error naming where, if there is no such field)
    virtual int components(const std::string& field, const std::string& where) const = 0;
    //- Whether x lies in the domain the particles may occupy
    virtual bool inDomain(const Vec<D>& x) const = 0;
    //- Whether x lies on the side of the symmetry planes the case holds (everywhere without planes)
    virtual bool onKeptSide(const Vec<D>& x) const {
        (void)x;
        return true;
    }
    //- The wall and body sets
    virtual std::vector<std::string> solidNames() const = 0;
    //- Force and moment of the fluid on a wall or body set (moment about its referencePoint)
    virtual SolidLoads<D> solidLoads(const std::string& set) const = 0;
    //- At a point x on the surface of a wall or body set: the pressure extrapolated from the
    //  fluid as the wall boundary does it (AdamiWall.hpp, with gravity, body force and the
    //  set's acceleration), and the fluid's kernel sum there, sum_f V_f W(x - x_f), which is
    //  about 0.5 where fluid fills the half space in front of a flat surface and 0 where dry
    struct SurfaceSample {
        Real pressure = 0, kernelSum = 0;
    };
    virtual SurfaceSample sampleSurface(const std::string& set, const Vec<D>& x) const = 0;
    //- How far a body set has moved since it was generated (zero for walls)
    virtual Vec<D> displacement(const std::string& set) const = 0;
    //- How a body set has turned about its reference point since it was generated: the
    //  angle in 2D (counterclockwise [rad]), the quaternion (w, x, y, z) in 3D
    //  (bodies/RigidRotation.hpp; unturned for walls and bodies that do not turn)
    virtual std::vector<Real> orientation(const std::string& set) const = 0;
    //- A body set's motion since generation: moved by displacement, then turned about its
    //  reference point now
    struct BodyFrame {
        Vec<D> moved, reference;
        std::vector<Real> orientation;
        Rotation<D> turned = rotationOf<D>(orientation);
        bool turns = orientation != unturnedOrientation<D>();
        //- Where a point of the body, given where it was at generation, is now
        Vec<D> operator()(const Vec<D>& generated) const {
            return turns ? Vec<D>(reference + turned * (generated + moved - reference)) : Vec<D>(generated + moved);
        }
    };
    BodyFrame bodyFrame(const std::string& set) const {
        return {displacement(set), referencePoint(set), orientation(set)};
    }
    //- A body set's reference point now (walls: the origin)
    virtual Vec<D> referencePoint(const std::string& set) const = 0;
};

//- When a function object samples: every call (interval 0), or at the multiples of its
//  writeInterval that a step reaches or passes
class SampleSchedule {
public:
    explicit SampleSchedule(Real interval = 0) : interval_(interval) {}
    bool due(Real t);

private:
    Real interval_, next_ = -1;
};

//- Refuse (at the entry's key) a name that is not one of the case's wall and body sets
void checkSolidSet(const Dictionary& entry, const std::string& key, const std::string& set,
                   const std::vector<std::string>& solids);

//- postProcessing/<name>/<startTime>/<name>.dat, opened for writing (the folders created)
TableFile openFunctionObjectFile(const Case& c, const std::string& name, const std::string& startTimeName);

template <int D>
class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    //- Called after every step (and once at the start time)
    virtual void execute(const SimulationState<D>& state) = 0;
};

//- The function objects' run-time selection table: made from (entry, case, start time's
//  name, the running simulation)
template <int D>
using FunctionObjectSelector =
    Selector<FunctionObject<D>, const Dictionary&, const Case&, const std::string&, const SimulationState<D>&>;

//- Registers a function object T<D> of each dimension under its type name (in T's own file)
template <template <int> class T>
using AddFunctionObject = AddInEveryDimension<FunctionObjectSelector, T>;

//- The function objects of system/controlDict
template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Case& c, const std::string& startTimeName,
                                                                    const SimulationState<D>& state);

}  // namespace sph
