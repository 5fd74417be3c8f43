// Description
//     hullPressure (3D): the pressure on a body's surface given as a triangle mesh (an STL or
//     PLY file, placed as the body was generated), sampled at each face's centroid as
//     surfacePressure samples its sensors (the wall boundary's extrapolation from the fluid;
//     a face is wetted where the fluid's kernel sum reaches wetThreshold, a dry face reads 0),
//     moving and turning with the body. Faces on the removed side of a symmetry plane are left
//     out, so the figures are those of the part of the body the case holds, as the forces
//     function object's. Written to postProcessing/<name>/<startTime>/:
//       <name>.dat   per sample: time, the wetted area [m^2], the pressure force -sum p n A
//                    over the faces [N] (beside the forces function object's pair-term force:
//                    the two agree as the surface extrapolation and the particle sums do), and
//                    the same for each patch (faces whose centroid lies in a box, at zero
//                    displacement)
//       surface/<name>_<k>.vtp, <name>.pvd   the surface where the body is, at every
//                    surfaceWriteInterval, with per face p [Pa], Cp = p / (0.5 rho0 V^2) (V:
//                    referenceSpeed) and wet: the slamming pressure painted on the hull in ParaView
// Usage (system/controlDict)
//     functions:
//       - type: hullPressure
//         body: hull
//         surface: {file: constant/geometry/hull.stl}      # with scale, rotate, translate as the shape
//         patches: [{name: keel, min: [-1, -1, 0], max: [1, 1, 0.05]}]
//         referenceSpeed: 5
//         writeInterval: 1e-4
//         surfaceWriteInterval: 1e-3

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "geometry/TriangulatedSurface.hpp"
#include "io/SurfaceFile.hpp"
#include "io/VtkErrors.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <fstream>

namespace sph {

namespace {

template <int D>
class HullPressure : public FunctionObject<D> {
public:
    HullPressure(const Dictionary& dict, const Case& c, const std::string& startTimeName,
                 const SimulationState<D>& state) {
        if (D != 3) dict.error("type", "hullPressure is for 3D bodies; in 2D use surfacePressure");
        const std::string name = dict.word("name");
        name_ = name;
        body_ = dict.word("body");
        checkSolidSet(dict, "body", body_, state.solidNames());
        const Dictionary surface = dict.subDict("surface");
        PlacedSurface placed = readPlacedSurface(surface, c.root());
        const TriangulatedSurface checked(placed.mesh, placed.where);  // closed, facing out
        TriangleMesh& mesh = placed.mesh;
        const auto frame = state.bodyFrame(body_);
        std::size_t removed = 0;
        for (const auto& t : mesh.triangles) {
            const Vec<3>&a = mesh.points[t[0]], &b = mesh.points[t[1]], &cc = mesh.points[t[2]];
            const Vec<3> n = (b - a).cross(cc - a);
            const Vec<3> centroid = (a + b + cc) / 3;
            if (!state.onKeptSide(lift(centroid))) {
                ++removed;
                continue;
            }
            if (!state.inDomain(frame(lift(centroid))))
                surface.error("file", "face centroid at (" + std::to_string(centroid.x()) + ", " +
                                          std::to_string(centroid.y()) + ", " + std::to_string(centroid.z()) +
                                          ") lies outside the domain of the particles");
            faces_.push_back({t, centroid, n.normalized(), 0.5 * n.norm()});
        }
        if (faces_.empty()) surface.error("file", "no face of the surface lies on the side the case holds");
        every_.resize(faces_.size());
        for (std::size_t f = 0; f < faces_.size(); ++f) every_[f] = f;
        mesh_ = std::move(mesh);
        for (const Dictionary& patch : dict.list("patches")) {
            const Vec<3> lo = patch.vector<3>("min"), hi = patch.vector<3>("max");
            Patch p{patch.word("name"), {}};
            for (std::size_t f = 0; f < faces_.size(); ++f)
                if ((faces_[f].centroid.array() >= lo.array()).all() &&
                    (faces_[f].centroid.array() <= hi.array()).all())
                    p.faces.push_back(f);
            if (p.faces.empty()) patch.error("min", "patch '" + p.name + "' holds no face of the surface");
            patches_.push_back(std::move(p));
        }
        wetThreshold_ = dict.scalar("wetThreshold");
        rho0_ = Dictionary::read(c.constant("fluidProperties"), "fluidProperties").scalar("rho0");
        if (dict.has("referenceSpeed")) speed_ = dict.scalar("referenceSpeed");
        schedule_ = SampleSchedule(dict.has("writeInterval") ? dict.scalar("writeInterval") : 0);
        surfaceSchedule_ =
            SampleSchedule(dict.has("surfaceWriteInterval")
                               ? dict.scalar("surfaceWriteInterval")
                               : Dictionary::read(c.system("controlDict"), "controlDict").scalar("writeInterval"));
        out_ = openFunctionObjectFile(c, name, startTimeName);
        folder_ = out_.path().parent_path();
        Real area = 0;
        for (const Face& f : faces_) area += f.area;
        out_ << "# Pressure on the surface of '" << body_ << "' (" << placed.where << "): " << faces_.size()
             << " faces, " << area << " m^2";
        if (removed) out_ << " (" << removed << " faces on the removed side of the symmetry planes left out)";
        out_ << "\n# wetted area [m^2] and the pressure force F = -sum p n A [N] over the faces, then per patch\n# Time"
             << "  wettedArea  F_x  F_y  F_z";
        for (const Patch& p : patches_)
            out_ << "  " << p.name << ":wettedArea  " << p.name << ":F_x  " << p.name << ":F_y  " << p.name << ":F_z";
        out_ << "\n";
    }

    void execute(const SimulationState<D>& state) override {
        const Real t = state.time();
        const bool sample = schedule_.due(t), surface = surfaceSchedule_.due(t);
        if (!sample && !surface) return;
        const auto frame = state.bodyFrame(body_);
        p_.resize(faces_.size()), wet_.resize(faces_.size());
        for (std::size_t f = 0; f < faces_.size(); ++f) {
            const auto s = state.sampleSurface(body_, frame(lift(faces_[f].centroid)));
            wet_[f] = s.kernelSum >= wetThreshold_;
            p_[f] = wet_[f] ? s.pressure : 0;
        }
        if (sample) {
            out_ << t;
            auto sum = [&](const auto& faces) {
                Real wetted = 0;
                Vec<3> F = Vec<3>::Zero();
                for (std::size_t f : faces) {
                    const Vec<3> n = turn(frame, faces_[f].normal);
                    F -= p_[f] * faces_[f].area * n;
                    if (wet_[f]) wetted += faces_[f].area;
                }
                out_ << "  " << wetted << "  " << F.x() << "  " << F.y() << "  " << F.z();
            };
            sum(every_);
            for (const Patch& p : patches_) sum(p.faces);
            out_ << "\n";
            out_.flush();
        }
        if (surface && !out_.path().empty()) writeSurface(frame, t);
    }

private:
    struct Face {
        std::array<long, 3> corners;
        Vec<3> centroid, normal;  // at generation
        Real area;
    };
    struct Patch {
        std::string name;
        std::vector<std::size_t> faces;
    };
    using Frame = typename SimulationState<D>::BodyFrame;

    static Vec<D> lift(const Vec<3>& x) {
        Vec<D> y = Vec<D>::Zero();
        for (int d = 0; d < D; ++d) y[d] = x[d];
        return y;
    }
    static Vec<3> drop(const Vec<D>& x) {
        Vec<3> y = Vec<3>::Zero();
        for (int d = 0; d < D; ++d) y[d] = x[d];
        return y;
    }
    //- A direction of the body as generated, turned as the body is now
    static Vec<3> turn(const Frame& frame, const Vec<3>& n) {
        return frame.turns ? drop(Vec<D>(frame.turned * lift(n))) : n;
    }

    void writeSurface(const Frame& frame, Real t) {
        auto points = vtkSmartPointer<vtkPoints>::New();
        points->SetDataTypeToDouble();
        for (const Vec<3>& x : mesh_.points) {
            const Vec<3> y = drop(frame(lift(x)));
            points->InsertNextPoint(y.x(), y.y(), y.z());
        }
        auto cells = vtkSmartPointer<vtkCellArray>::New();
        auto pressure = vtkSmartPointer<vtkDoubleArray>::New(), cp = vtkSmartPointer<vtkDoubleArray>::New(),
             wet = vtkSmartPointer<vtkDoubleArray>::New();
        pressure->SetName("p");
        cp->SetName("Cp");
        wet->SetName("wet");
        for (std::size_t f = 0; f < faces_.size(); ++f) {
            const vtkIdType ids[3] = {faces_[f].corners[0], faces_[f].corners[1], faces_[f].corners[2]};
            cells->InsertNextCell(3, ids);
            pressure->InsertNextValue(p_[f]);
            cp->InsertNextValue(speed_ > 0 ? p_[f] / (0.5 * rho0_ * speed_ * speed_) : 0);
            wet->InsertNextValue(wet_[f] ? 1 : 0);
        }
        auto poly = vtkSmartPointer<vtkPolyData>::New();
        poly->SetPoints(points);
        poly->SetPolys(cells);
        poly->GetCellData()->AddArray(pressure);
        if (speed_ > 0) poly->GetCellData()->AddArray(cp);
        poly->GetCellData()->AddArray(wet);
        std::filesystem::create_directories(folder_ / "surface");
        const std::string file = "surface/" + name_ + "_" + std::to_string(written_.size()) + ".vtp";
        auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
        VtkErrors errors(writer);
        writer->SetFileName((folder_ / file).c_str());
        writer->SetInputData(poly);
        if (writer->Write() != 1 || !errors.message.empty())
            fail("cannot write " + (folder_ / file).string() + (errors.message.empty() ? "" : ": " + errors.message));
        written_.push_back({t, file});
        // the series, replaced whole
        const std::filesystem::path pvd = folder_ / (name_ + ".pvd"), temporary = pvd.string() + ".writing";
        {
            std::ofstream out(temporary);
            out.precision(12);
            out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
            for (const auto& [time, name] : written_)
                out << "  <DataSet timestep=\"" << time << "\" file=\"" << name << "\"/>\n";
            out << "</Collection>\n</VTKFile>\n";
            if (!out) fail("cannot write " + temporary.string());
        }
        std::filesystem::rename(temporary, pvd);
    }

    std::string name_, body_;
    TriangleMesh mesh_;
    std::vector<Face> faces_;
    std::vector<Patch> patches_;
    std::vector<std::size_t> every_;  // 0, 1, ... faces - 1: the whole surface as a patch
    Real wetThreshold_ = 0.15, rho0_ = 1000, speed_ = 0;
    SampleSchedule schedule_, surfaceSchedule_;
    TableFile out_;
    std::filesystem::path folder_;
    std::vector<Real> p_;
    std::vector<char> wet_;
    std::vector<std::pair<Real, std::string>> written_;
};

const AddFunctionObject<HullPressure> added("hullPressure");

}  // namespace

}  // namespace sph
