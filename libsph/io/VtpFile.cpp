#include "io/VtpFile.hpp"

#include "io/VtkErrors.hpp"

#include "core/RunId.hpp"

#include "core/Error.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <sstream>

namespace fs = std::filesystem;

namespace sph {

namespace {

template <class T>
vtkSmartPointer<T> make() {
    return vtkSmartPointer<T>::New();
}

// VTK's errors reach the user as an Error naming the file, not as console output
struct QuietVtk {
    QuietVtk() { vtkObject::GlobalWarningDisplayOff(); }
};
const QuietVtk quietVtk;

vtkSmartPointer<vtkDoubleArray> doubleArray(const std::string& name, int components, vtkIdType tuples) {
    auto a = make<vtkDoubleArray>();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(tuples);
    return a;
}

}  // namespace

void writeVtp(const ParticleSet& set, double time, const fs::path& file) {
    const vtkIdType n = static_cast<vtkIdType>(set.size());
    const int dim = set.dimension();
    auto poly = make<vtkPolyData>();

    auto points = make<vtkPoints>();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    const auto& position = set.field("position").values;
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d) p[d] = position[i * dim + d];
        points->SetPoint(i, p);
    }
    poly->SetPoints(points);

    auto offsets = make<vtkIdTypeArray>();
    auto connectivity = make<vtkIdTypeArray>();
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
    for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
    auto vertices = make<vtkCellArray>();
    vertices->SetData(offsets, connectivity);
    poly->SetVerts(vertices);

    std::ostringstream units;
    for (const auto& f : set.fields()) {
        units << f.name << " " << f.unit << "\n";
        if (f.name == "position") continue;
        const int out = f.components == 1 ? 1 : 3;
        auto a = doubleArray(f.name, out, n);
        for (vtkIdType i = 0; i < n; ++i)
            for (int c = 0; c < out; ++c)
                a->SetComponent(i, c, c < f.components ? f.values[i * f.components + c] : 0.0);
        poly->GetPointData()->AddArray(a);
    }

    vtkFieldData* fd = poly->GetFieldData();
    auto timeValue = doubleArray("TimeValue", 1, 1);
    timeValue->SetValue(0, time);
    fd->AddArray(timeValue);
    auto dimension = make<vtkIntArray>();
    dimension->SetName("dimension");
    dimension->InsertNextValue(dim);
    fd->AddArray(dimension);
    auto kind = make<vtkStringArray>();
    kind->SetName("setKind");
    kind->InsertNextValue(kindName(set.kind()));
    fd->AddArray(kind);
    auto unitArray = make<vtkStringArray>();
    unitArray->SetName("fieldUnits");
    std::istringstream lines(units.str());
    for (std::string line; std::getline(lines, line);) unitArray->InsertNextValue(line);
    fd->AddArray(unitArray);
    auto run = make<vtkStringArray>();
    run->SetName("runId");
    run->InsertNextValue(runId());
    fd->AddArray(run);
    for (const auto& [name, values] : set.attributes()) {
        auto a = doubleArray(name, 1, static_cast<vtkIdType>(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
        fd->AddArray(a);
    }

    const fs::path temporary = file.string() + ".writing";
    auto writer = make<vtkXMLPolyDataWriter>();
    VtkErrors errors(writer);
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();
    const int written = writer->Write();
    if (written != 1 || writer->GetErrorCode() != vtkErrorCode::NoError || !errors.message.empty()) {
        if (errors.message.empty())
            errors.message = writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError
                                 ? "the file could not be written whole (disk full or file size limit?)"
                                 : vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
        std::error_code ec;
        fs::remove(temporary, ec);
        fail("cannot write " + file.string() + ": " + errors.message);
    }
    fs::rename(temporary, file);
}

ParticleSet readVtp(const fs::path& file, double* time) {
    if (!fs::exists(file)) fail("cannot read " + file.string() + ": no such file");
    auto reader = make<vtkXMLPolyDataReader>();
    VtkErrors errors(reader);
    reader->SetFileName(file.c_str());
    reader->Update();
    if (!errors.message.empty() || reader->GetErrorCode() != 0)
        fail("cannot read " + file.string() + ": " +
             (errors.message.empty() ? "not a VTK PolyData file" : errors.message));
    vtkPolyData* poly = reader->GetOutput();
    vtkFieldData* fd = poly->GetFieldData();
    auto* dimArray = vtkIntArray::SafeDownCast(fd->GetAbstractArray("dimension"));
    auto* kindArray = vtkStringArray::SafeDownCast(fd->GetAbstractArray("setKind"));
    auto* unitArray = vtkStringArray::SafeDownCast(fd->GetAbstractArray("fieldUnits"));
    if (!dimArray || !kindArray || !unitArray)
        fail(file.string() + " is not a particle set written by this suite (no dimension/setKind/fieldUnits)");
    const int dim = dimArray->GetValue(0);
    ParticleSet set(file.stem().string(), kindFromName(kindArray->GetValue(0)), dim);
    const vtkIdType n = poly->GetNumberOfPoints();
    for (vtkIdType k = 0; k < unitArray->GetNumberOfValues(); ++k) {
        std::istringstream line(unitArray->GetValue(k));
        std::string name, unit;
        line >> name >> unit;
        int components = 1;
        if (name == "position") {
            components = dim;
        } else {
            vtkDataArray* a = poly->GetPointData()->GetArray(name.c_str());
            if (!a) fail(file.string() + ": field '" + name + "' listed in fieldUnits has no array");
            components = a->GetNumberOfComponents() == 1 ? 1 : dim;
        }
        set.addField(name, unit, components);
    }
    set.resize(static_cast<std::size_t>(n));
    for (auto& f : set.fields()) {
        if (f.name == "position") {
            for (vtkIdType i = 0; i < n; ++i) {
                double p[3];
                poly->GetPoint(i, p);
                for (int d = 0; d < dim; ++d) f.values[i * dim + d] = p[d];
            }
            continue;
        }
        vtkDataArray* a = poly->GetPointData()->GetArray(f.name.c_str());
        for (vtkIdType i = 0; i < n; ++i)
            for (int c = 0; c < f.components; ++c) f.values[i * f.components + c] = a->GetComponent(i, c);
    }
    for (int k = 0; k < fd->GetNumberOfArrays(); ++k) {
        vtkDataArray* a = fd->GetArray(k);
        if (!a) continue;  // string arrays
        const std::string name = a->GetName();
        if (name == "TimeValue") {
            if (time) *time = a->GetComponent(0, 0);
            continue;
        }
        if (name == "dimension") continue;
        std::vector<Real> values(static_cast<std::size_t>(a->GetNumberOfTuples()));
        for (std::size_t i = 0; i < values.size(); ++i) values[i] = a->GetComponent(static_cast<vtkIdType>(i), 0);
        set.setAttribute(name, std::move(values), file.string());
    }
    return set;
}

}  // namespace sph
