#include "io/TimeSeries.hpp"

#include "core/Error.hpp"

#include <fstream>
#include <map>

namespace fs = std::filesystem;

namespace sph {

std::vector<std::string> writeTimeSeries(const Case& c) {
    std::map<std::string, std::vector<std::pair<TimeFolder, std::string>>> series;
    for (const auto& t : c.times())
        for (const auto& entry : fs::directory_iterator(c.timePath(t.name)))
            if (entry.path().extension() == ".vtp")
                series[entry.path().stem().string()].push_back({t, t.name + "/" + entry.path().filename().string()});

    // a series whose set no time folder holds any more (a body removed from the case) goes
    for (const auto& entry : fs::directory_iterator(c.root()))
        if (entry.path().extension() == ".pvd" && !series.count(entry.path().stem().string())) fs::remove(entry.path());

    std::vector<std::string> names;
    for (const auto& [set, files] : series) {
        const fs::path file = c.root() / (set + ".pvd");
        const fs::path temporary = file.string() + ".writing";
        {
            std::ofstream out(temporary);
            if (!out) fail("cannot write " + file.string());
            out.precision(17);
            out << "<?xml version=\"1.0\"?>\n"
                << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                << "  <Collection>\n";
            for (const auto& [time, path] : files)
                out << "    <DataSet timestep=\"" << time.value << "\" group=\"\" part=\"0\" file=\"" << path
                    << "\"/>\n";
            out << "  </Collection>\n</VTKFile>\n";
            if (!out) fail("cannot write " + file.string());
        }
        fs::rename(temporary, file);
        names.push_back(set);
    }
    return names;
}

}  // namespace sph
