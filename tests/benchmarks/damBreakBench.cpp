// Description
//     Speed of sphSolve's default method on the dam break (tutorials/damBreak at other
//     spacings; in 3D its scheme on a column 0.6 m x 0.3 m x 0.6 m high at one end of a
//     tank 1.6 m x 0.3 m): particle-steps per second, pair interactions per second, wall time
//     per simulated second and the run's memory per particle (resident memory it added,
//     over fluid and solid particles), for each spacing and thread count. Run by `cmake
//     --build build --target bench`; a benchmark that prints figures, not a test.
//     Measured from the developed flow (by default t = 0.3 s in 2D, the surge running along
//     the floor, computed first on all threads; 0.05 s in 3D, the column collapsing): from
//     rest the particles sit on the lattice and the passes run up to 2x faster than in the
//     moving flow, which would flatter the figures.
//     -scheme slamming runs the slamming tutorials' pair work instead (wedgeEntry's scheme
//     without its damping layer: h = 2 dx, particle shifting; 2.4x the pairs of h = 1.3 dx).
// Usage
//     damBreakBench [-dimension 2|3] [-scheme damBreak|slamming] [-steps N] [-dx a,b,...]
//                   [-threads 1,2] [-developTime T]

#include "generation/ParticleGenerator.hpp"
#include "io/TimeFolder.hpp"
#include "solver/Simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <malloc.h>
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

std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The 2D tutorial at spacing dx; in 3D its scheme and fluid on a 3D column and tank; with
// slamming, wedgeEntry's scheme
fs::path makeCase(int dimension, double dx, bool slamming) {
    const fs::path tutorial = fs::path(SPH_SOURCE_DIR) / "tutorials" / "damBreak";
    const fs::path root = fs::temp_directory_path() / ("damBreakBench." + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(tutorial / "system", root / "system");
    fs::copy(tutorial / "constant", root / "constant");
    const std::string spacing = "dx: " + std::to_string(dx);
    const std::string generate = read(root / "system" / "sphGenerateDict"),
                      properties = read(root / "constant" / "fluidProperties");
    if (dimension == 2) {
        std::ofstream(root / "system" / "sphGenerateDict")
            << std::regex_replace(generate, std::regex("dx: [0-9.]+"), spacing);
    } else {
        std::ofstream(root / "system" / "sphGenerateDict") << "dimension: 3\n"
                                                           << spacing << R"(
tank:
  shape: {type: box, min: [0, 0, 0], max: [1.6, 0.3, 1.0]}
  openTop: true
fluid:
  - name: column
    shape: {type: box, min: [0, 0, 0], max: [0.6, 0.3, 0.6]}
)";
        // c0 = 10 sqrt(2 g H), H = 0.6 m, as the 2D tutorial's
        std::ofstream(root / "constant" / "fluidProperties")
            << std::regex_replace(std::regex_replace(properties, std::regex("c0: [0-9.]+"), "c0: 34.31"),
                                  std::regex("gravity:.*"), "gravity: [0, 0, -9.81]");
    }
    if (slamming)  // wedgeEntry's pair work (its damping layer would change the dam break's flow)
        std::ofstream(root / "system" / "sphSchemes")
            << "kernel: wendlandC2\nhdx: 2\nshifting: {type: fickian, coefficient: 1}\n";
    const sph::Case c(root);
    if (dimension == 2)
        sph::writeTimeFolder(c, "0", 0.0, sph::generateParticles<2>(sph::GenerationSpec<2>::read(c)));
    else
        sph::writeTimeFolder(c, "0", 0.0, sph::generateParticles<3>(sph::GenerationSpec<3>::read(c)));
    return root;
}

// Run the case from 0 to t on all threads and write that state as the benchmark's start
template <int D>
void develop(const fs::path& root, double t) {
    if (t <= 0) return;
    sph::Simulation<D> run(sph::Case(root), false);
    while (run.time() < t) run.step(std::min<double>(run.stableTimeStep(), t - run.time() + 1e-12));
    sph::writeTimeFolder(sph::Case(root), sph::Case::timeName(t), t, run.sets());
}

// Resident memory of this process [bytes], after what is freed is given back
double residentBytes() {
    ::malloc_trim(0);
    std::ifstream statm("/proc/self/statm");
    double pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

template <int D>
void bench(double dx, const std::vector<double>& threads, int steps, double developTime, bool slamming) {
    const fs::path root = makeCase(D, dx, slamming);
    develop<D>(root, developTime);
    for (const double t : threads) {
        omp_set_num_threads(static_cast<int>(t));
        const double before = residentBytes();
        sph::Simulation<D> run(sph::Case(root), false);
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
        const double bytes = (residentBytes() - before) / static_cast<double>(all);
        std::printf("%8g %8.0f %9zu %8.0f %10.2f %16.3g %16.3g %22.1f %16.0f\n", dx, n, all, t, wall, n * steps / wall,
                    pairs / wall, wall / (run.time() - t0), bytes);
        std::fflush(stdout);
    }
    fs::remove_all(root);
}

}  // namespace

int main(int argc, char** argv) {
    int steps = 400, dimension = 2;
    std::string scheme = "damBreak";
    double developTime = -1;
    std::vector<double> spacings, threads{1, 2};
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string o = argv[i];
        if (o == "-steps")
            steps = std::atoi(argv[i + 1]);
        else if (o == "-scheme")
            scheme = argv[i + 1];
        else if (o == "-dimension")
            dimension = std::atoi(argv[i + 1]);
        else if (o == "-dx")
            spacings = list(argv[i + 1]);
        else if (o == "-threads")
            threads = list(argv[i + 1]);
        else if (o == "-developTime")
            developTime = std::atof(argv[i + 1]);
        else
            dimension = 0;
    }
    if ((dimension != 2 && dimension != 3) || argc % 2 == 0 || (scheme != "damBreak" && scheme != "slamming")) {
        std::fprintf(stderr,
                     "usage: damBreakBench [-dimension 2|3] [-scheme damBreak|slamming] [-steps N] [-dx a,b] "
                     "[-threads 1,2] [-developTime T]\n");
        return 1;
    }
    if (spacings.empty()) spacings = dimension == 2 ? std::vector<double>{0.01, 0.005} : std::vector<double>{0.01};
    if (developTime < 0) developTime = dimension == 2 ? 0.3 : 0.05;
    if (!std::getenv("SPH_ETC")) setenv("SPH_ETC", (std::string(SPH_SOURCE_DIR) + "/etc").c_str(), 1);
    const bool slamming = scheme == "slamming";
    std::printf("%dD dam break (tutorials/%s's scheme), %d steps from t = %g s\n\n", dimension,
                slamming ? "wedgeEntry" : "damBreak", steps, developTime);
    std::printf("%8s %8s %9s %8s %10s %16s %16s %22s %16s\n", "dx [m]", "fluid", "all", "threads", "wall [s]",
                "particle-steps/s", "pairs/s", "wall s per simulated s", "bytes/particle");
    for (const double dx : spacings) {
        if (dimension == 2)
            bench<2>(dx, threads, steps, developTime, slamming);
        else
            bench<3>(dx, threads, steps, developTime, slamming);
    }
}
