#pragma once
// Description
//     A particle set as a VTK XML PolyData file (.vtp), the format of the time folders.
//     Points are the particle positions, one vertex cell per particle (so ParaView draws them),
//     every registered field a point-data array under its own name (vectors padded to 3
//     components), and field data: TimeValue [s], dimension, setKind, fieldUnits
//     ("name unit" per field), runId (the run that wrote it) and each set attribute. All arrays are Float64 in raw binary,
//     so a written state reads back bit-exact: a restart loses nothing.
//     Files are written to a temporary name and renamed, so an interrupted write never
//     leaves a damaged file under the final name.

#include "particles/ParticleSet.hpp"

#include <filesystem>

namespace sph {

void writeVtp(const ParticleSet& set, double time, const std::filesystem::path& file);

//- Read a set; its name is the file's stem
ParticleSet readVtp(const std::filesystem::path& file, double* time = nullptr);

}  // namespace sph
