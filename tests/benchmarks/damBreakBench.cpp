// Description
//     Speed of sphSolve's default method on the 2D dam break (tutorials/damBreak at other
//     spacings): particle-steps per second, pair interactions per second and wall time per
//     simulated second, for each spacing and thread count. Run by `cmake --build build
//     --target bench`; a benchmark that prints figures, not a test.
//     Measured from the developed flow (by default t = 0.3 s, the surge running along the
//     floor, computed first on all threads): from rest the particles sit on the lattice and
//     the passes run up to 2x faster than in the moving flow, which would flatter the figures.
// Usage
//     damBreakBench [-steps N] [-dx a,b,...] [-threads 1,2] [-developTime T]

#include "generation/ParticleGenerator.hpp"
#include "io/TimeFolder.hpp"
#include "solver/Simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::vector<double> list(const std::string& text) {
    std::vector<double> v;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');) v.push_back(std::stod(item));
    return v;
}

fs::path makeCase(double dx) {
    const fs::path tutorial = fs::path(SPH_SOURCE_DIR) / "tutorials" / "damBreak";
    const fs::path root = fs::temp_directory_path() / ("damBreakBench." + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(tutorial / "system", root / "system");
    fs::copy(tutorial / "constant", root / "constant");
    std::ifstream in(root / "system" / "sphGenerateDict");
    std::stringstream text;
    text << in.rdbuf();
    in.close();
    std::ofstream(root / "system" / "sphGenerateDict")
        << std::regex_replace(text.str(), std::regex("dx: [0-9.]+"), "dx: " + std::to_string(dx));
    const sph::Case c(root);
    const auto spec = sph::GenerationSpec<2>::read(c);
    sph::writeTimeFolder(c, "0", 0.0, sph::generateParticles<2>(spec));
    return root;
}

// Run the case from 0 to t on all threads and write that state as the benchmark's start
void develop(const fs::path& root, double t) {
    if (t <= 0) return;
    sph::Simulation<2> run(sph::Case(root), false);
    while (run.time() < t) run.step(std::min<double>(run.stableTimeStep(), t - run.time() + 1e-12));
    sph::writeTimeFolder(sph::Case(root), sph::Case::timeName(t), t, run.sets());
}

}  // namespace

int main(int argc, char** argv) {
    int steps = 400;
    double developTime = 0.3;
    std::vector<double> spacings{0.01, 0.005}, threads{1, 2};
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string o = argv[i];
        if (o == "-steps")
            steps = std::atoi(argv[i + 1]);
        else if (o == "-dx")
            spacings = list(argv[i + 1]);
        else if (o == "-threads")
            threads = list(argv[i + 1]);
        else if (o == "-developTime")
            developTime = std::atof(argv[i + 1]);
        else {
            std::fprintf(stderr, "usage: damBreakBench [-steps N] [-dx a,b] [-threads 1,2] [-developTime T]\n");
            return 1;
        }
    }
    if (!std::getenv("SPH_ETC")) setenv("SPH_ETC", (std::string(SPH_SOURCE_DIR) + "/etc").c_str(), 1);
    std::printf("2D dam break (tutorials/damBreak), default scheme, %d steps from t = %g s\n\n", steps, developTime);
    std::printf("%8s %8s %9s %8s %10s %16s %16s %22s\n", "dx [m]", "fluid", "all", "threads", "wall [s]",
                "particle-steps/s", "pairs/s", "wall s per simulated s");
    for (const double dx : spacings) {
        const fs::path root = makeCase(dx);
        develop(root, developTime);
        for (const double t : threads) {
            omp_set_num_threads(static_cast<int>(t));
            sph::Simulation<2> run(sph::Case(root), false);
            const double t0 = run.time();
            std::size_t pairs = 0;
            const auto start = std::chrono::steady_clock::now();
            for (int k = 0; k < steps; ++k) {
                run.step(run.stableTimeStep());
                pairs += run.pairCount();
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::size_t all = 0;
            for (const auto& s : run.sets()) all += s.size();
            const double n = static_cast<double>(run.fluid().size());
            std::printf("%8g %8.0f %9zu %8.0f %10.2f %16.3g %16.3g %22.1f\n", dx, n, all, t, wall, n * steps / wall,
                        pairs / wall, wall / (run.time() - t0));
            std::fflush(stdout);
        }
        fs::remove_all(root);
    }
}
