#pragma once
// A case directory in a fresh temporary folder, filled with the given dictionary texts.

#include "case/Case.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

namespace sph::test {

class TempCase {
public:
    explicit TempCase(const std::map<std::string, std::string>& files) {
        static int counter = 0;
        root_ = std::filesystem::temp_directory_path() /
                ("sphTestCase." + std::to_string(::getpid()) + "." + std::to_string(counter++));
        std::filesystem::remove_all(root_);
        std::filesystem::create_directories(root_ / "system");
        std::filesystem::create_directories(root_ / "constant");
        for (const auto& [name, text] : files) write(name, text);
    }
    ~TempCase() { std::filesystem::remove_all(root_); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(root_ / name) << text; }
    const std::filesystem::path& root() const { return root_; }
    Case get() const { return Case(root_); }

private:
    std::filesystem::path root_;
};

//- A 2D case: generate dictionary body as given, cubic spline with hdx 1.3, water
inline std::map<std::string, std::string> case2D(const std::string& generateDict,
                                                 const std::string& gravity = "[0, -9.81]",
                                                 const std::string& schemes = "kernel: cubicSpline\nhdx: 1.3\n") {
    return {{"system/sphGenerateDict", generateDict},
            {"system/sphSchemes", schemes},
            {"constant/fluidProperties", "rho0: 1000\nc0: 20\ngravity: " + gravity + "\n"}};
}

}  // namespace sph::test
