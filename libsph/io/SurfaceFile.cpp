#include "io/SurfaceFile.hpp"

#include "core/Error.hpp"
#include "io/VtkErrors.hpp"

#include <vtkAbstractPolyDataReader.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>

namespace sph {

TriangleMesh readSurfaceFile(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) fail("cannot read " + file.string() + ": no such file");
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    vtkSmartPointer<vtkAbstractPolyDataReader> reader;
    if (extension == ".stl")
        reader = vtkSmartPointer<vtkSTLReader>::New();
    else if (extension == ".ply")
        reader = vtkSmartPointer<vtkPLYReader>::New();
    else
        fail("cannot read " + file.string() + ": expected a surface mesh in an .stl or .ply file");
    VtkErrors errors(reader, true);
    reader->SetFileName(file.c_str());
    reader->Update();
    if (!errors.message.empty() || reader->GetOutput()->GetNumberOfPolys() == 0)
        fail("cannot read " + file.string() + ": " +
             (errors.message.empty() ? std::string("no triangles in it") : errors.message));

    auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
    triangles->SetInputConnection(reader->GetOutputPort());
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();  // merge coincident corners exactly
    clean->SetInputConnection(triangles->GetOutputPort());
    clean->SetTolerance(0.0);
    clean->ConvertPolysToLinesOff();
    clean->ConvertLinesToPointsOff();
    clean->ConvertStripsToPolysOff();
    clean->Update();
    vtkPolyData* poly = clean->GetOutput();

    TriangleMesh mesh;
    mesh.points.resize(static_cast<std::size_t>(poly->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
        double p[3];
        poly->GetPoint(i, p);
        mesh.points[static_cast<std::size_t>(i)] = Vec<3>(p[0], p[1], p[2]);
    }
    vtkCellArray* polys = poly->GetPolys();
    polys->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (polys->GetNextCell(n, ids))
        if (n == 3)
            mesh.triangles.push_back({static_cast<long>(ids[0]), static_cast<long>(ids[1]), static_cast<long>(ids[2])});
    if (mesh.triangles.empty()) fail("cannot read " + file.string() + ": no triangles in it");
    return mesh;
}

}  // namespace sph
