// The particle state files: a write/read round trip is bit-exact for every field and
// attribute, and a time folder is replaced whole or not at all.

#include "../TempCase.hpp"
#include "io/TimeFolder.hpp"
#include "io/TimeSeries.hpp"
#include "io/VtpFile.hpp"
#include "core/Error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

using namespace sph;
using sph::test::TempCase;

namespace {

ParticleSet randomSet(const std::string& name, SetKind kind, int dim, std::size_t n, unsigned seed) {
    ParticleSet set = ParticleSet::withStandardFields(name, kind, dim, n);
    set.addField("shiftingVelocity", "m/s", dim);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    for (auto& f : set.fields())
        for (auto& v : f.values) v = u(rng) * std::exp(u(rng) / 100);  // spans many exponents
    set.field("pressure").values[0] = -0.0;
    set.field("pressure").values[1] = 4.9406564584124654e-324;  // the smallest denormal
    std::vector<Real> reference{0.1, 1.0 / 3.0, std::nextafter(1.0, 2.0)};
    reference.resize(dim);
    set.setAttribute(attributes::referencePoint, reference);
    return set;
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST(vtpFile, roundTripIsBitExact) {
    const TempCase c(std::map<std::string, std::string>{});
    for (int dim : {1, 2, 3}) {
        const ParticleSet written = randomSet("body", SetKind::body, dim, 257, 7u + dim);
        const auto file = c.root() / ("set" + std::to_string(dim) + ".vtp");
        writeVtp(written, 0.125 + 1e-17 * dim, file);
        double time = -1;
        const ParticleSet read = readVtp(file, &time);
        EXPECT_EQ(time, 0.125 + 1e-17 * dim);
        EXPECT_EQ(read.name(), "set" + std::to_string(dim));
        EXPECT_EQ(read.kind(), SetKind::body);
        EXPECT_EQ(read.dimension(), dim);
        ASSERT_EQ(read.size(), written.size());
        ASSERT_EQ(read.fields().size(), written.fields().size());
        for (std::size_t k = 0; k < written.fields().size(); ++k) {
            const Field& a = written.fields()[k];
            const Field& b = read.field(a.name);
            EXPECT_EQ(b.unit, a.unit);
            EXPECT_EQ(b.components, a.components);
            ASSERT_EQ(b.values.size(), a.values.size());
            EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)), 0) << a.name;
        }
        EXPECT_EQ(read.attributes(), written.attributes());
    }
}

TEST(vtpFile, unreadableFileIsAnError) {
    const TempCase c(std::map<std::string, std::string>{});
    EXPECT_THROW(readVtp(c.root() / "missing.vtp"), Error);
    std::filesystem::create_directory(c.root() / "0");
    c.write("0/broken.vtp", "<VTKFile type=\"PolyData\"> not really");
    EXPECT_THROW(readVtp(c.root() / "0/broken.vtp"), Error);
}

// a set attribute the suite does not know, or one of the wrong length, is an error naming the file
TEST(vtpFile, unknownOrMisshapenAttributeIsAnErrorNamingTheFile) {
    const TempCase c(std::map<std::string, std::string>{});
    const auto file = c.root() / "body.vtp";
    writeVtp(randomSet("body", SetKind::body, 2, 4, 5), 0.0, file);
    const std::string text = slurp(file);
    ASSERT_NE(text.find("referencePoint"), std::string::npos);
    auto withName = [&](const std::string& name) {  // the same file with the attribute renamed
        std::string edited = text;
        edited.replace(edited.find("referencePoint"), name.size(), name);
        std::ofstream(file, std::ios::binary) << edited;
    };
    withName("referencePiont");  // misspelt: unknown
    EXPECT_THAT([&] { readVtp(file); },
                testing::ThrowsMessage<Error>(testing::AllOf(
                    testing::HasSubstr(file.string()), testing::HasSubstr("unknown set attribute 'referencePiont'"),
                    testing::HasSubstr("did you mean 'referencePoint'"))));
    withName("dampingSurface");  // known, but one number where the file has two
    EXPECT_THAT([&] { readVtp(file); },
                testing::ThrowsMessage<Error>(testing::AllOf(testing::HasSubstr(file.string()),
                                                             testing::HasSubstr("dampingSurface has 2 numbers"),
                                                             testing::HasSubstr("expected 1 number"))));
}

TEST(timeFolder, writeReplacesWholeFolderAndSeriesListsTimes) {
    const TempCase c(std::map<std::string, std::string>{});
    const Case cs = c.get();
    writeTimeFolder(cs, "0", 0.0,
                    {randomSet("fluid", SetKind::fluid, 2, 10, 1), randomSet("walls", SetKind::wall, 2, 5, 2)});
    writeTimeFolder(cs, "0.05", 0.05, {randomSet("fluid", SetKind::fluid, 2, 10, 3)});
    // rewriting 0/ with fewer sets leaves no stale file behind
    writeTimeFolder(cs, "0", 0.0, {randomSet("fluid", SetKind::fluid, 2, 10, 4)});
    EXPECT_FALSE(std::filesystem::exists(c.root() / "0/walls.vtp"));
    const auto sets = readTimeFolder(cs, "0");
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].field("mass").values, randomSet("fluid", SetKind::fluid, 2, 10, 4).field("mass").values);
    const std::string pvd = slurp(c.root() / "fluid.pvd");
    EXPECT_THAT(pvd, testing::HasSubstr("timestep=\"0\" group=\"\" part=\"0\" file=\"0/fluid.vtp\""));
    EXPECT_THAT(pvd,
                testing::HasSubstr("timestep=\"0.050000000000000003\" group=\"\" part=\"0\" file=\"0.05/fluid.vtp\""));
    // nothing but the time folders and series is left in the case
    for (const auto& e : std::filesystem::directory_iterator(c.root()))
        EXPECT_THAT(e.path().filename().string(), testing::Not(testing::HasSubstr("writing")));
}

TEST(timeFolder, failedWriteKeepsThePreviousFolder) {
    const TempCase c(std::map<std::string, std::string>{});
    const Case cs = c.get();
    writeTimeFolder(cs, "0", 0.0, {randomSet("fluid", SetKind::fluid, 2, 10, 1)});
    const std::string before = slurp(c.root() / "0/fluid.vtp");
    ParticleSet bad("a/b", SetKind::fluid, 2);  // a set name that cannot be a file name
    bad.addField("position", "m", 2);
    EXPECT_THROW(writeTimeFolder(cs, "0", 0.0, {randomSet("fluid", SetKind::fluid, 2, 10, 9), bad}), Error);
    EXPECT_EQ(slurp(c.root() / "0/fluid.vtp"), before);
}
