#pragma once
// A golden file: named lists of numbers in YAML (17 significant digits). Written only by
// updateGolden (tests/golden/updateGolden.cpp); the golden tests read and compare.

#include "core/Types.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::golden {

using Outputs = std::map<std::string, std::vector<Real>>;

inline std::string path(const std::string& name) { return SPH_SOURCE_DIR "/tests/golden/" + name + ".yaml"; }

inline void write(const std::string& name, const Outputs& values, const std::string& producer) {
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap;
    for (const auto& [key, v] : values) out << YAML::Key << key << YAML::Value << YAML::Flow << v;
    out << YAML::EndMap;
    std::ofstream file(path(name));
    file << "# Stored outputs of " << producer << " (written by updateGolden; see there)\n" << out.c_str() << "\n";
    if (!file) throw std::runtime_error("cannot write " + path(name));
}

inline Outputs read(const std::string& name) {
    Outputs values;
    for (const auto& entry : YAML::LoadFile(path(name)))
        values[entry.first.as<std::string>()] = entry.second.as<std::vector<Real>>();
    return values;
}

}  // namespace sph::golden
