#pragma once
// Description
//     Reading a closed surface given as a triangle mesh: STL (ASCII or binary, VTK's
//     vtkSTLReader) or PLY (vtkPLYReader). Coincident vertices are merged (an STL file repeats
//     each triangle's corners), polygons are split into triangles.

#include "core/Types.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace sph {

struct TriangleMesh {
    std::vector<Vec<3>> points;
    std::vector<std::array<long, 3>> triangles;  // corners, counterclockwise seen from outside
};

//- The mesh in file (.stl or .ply); an unreadable, empty or unknown file is an error naming it
TriangleMesh readSurfaceFile(const std::filesystem::path& file);

}  // namespace sph
