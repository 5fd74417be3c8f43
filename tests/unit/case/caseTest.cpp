// Time folders and the -time / -latestTime selection, as OpenFOAM's tools select times.

#include "../TempCase.hpp"
#include "case/ArgList.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {

std::vector<std::string> names(const std::vector<TimeFolder>& times) {
    std::vector<std::string> n;
    for (const auto& t : times) n.push_back(t.name);
    return n;
}

}  // namespace

TEST(caseDirectory, timeFoldersSortedByValue) {
    const test::TempCase c(std::map<std::string, std::string>{});
    for (const char* t : {"0", "0.1", "0.05", "1e-3", "2", "constantish", "0.1.bak"})
        std::filesystem::create_directory(c.root() / t);
    EXPECT_EQ(names(c.get().times()), (std::vector<std::string>{"0", "1e-3", "0.05", "0.1", "2"}));
    EXPECT_EQ(Case::timeName(0.1), "0.1");
    EXPECT_EQ(Case::timeName(0.30000000000000004), "0.3");
    EXPECT_EQ(Case::timeName(1.25e-5), "1.25e-05");
    EXPECT_THROW(Case(c.root() / "nonexistent"), Error);
}

TEST(caseDirectory, timeSelection) {
    const std::vector<TimeFolder> times{{0, "0"}, {0.1, "0.1"}, {0.2, "0.2"}, {0.30000000000000004, "0.3"}, {1, "1"}};
    EXPECT_EQ(names(selectTimes(times, "0.1:0.3")), (std::vector<std::string>{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(names(selectTimes(times, ":0.1,1")), (std::vector<std::string>{"0", "0.1", "1"}));
    EXPECT_EQ(names(selectTimes(times, "0.3")), (std::vector<std::string>{"0.3"}));
    EXPECT_EQ(names(selectTimes(times, "0.25:")), (std::vector<std::string>{"0.3", "1"}));
    EXPECT_THROW(selectTimes(times, "0.1:x"), Error);
}

TEST(caseDirectory, argumentsAndLatestTime) {
    const test::TempCase c(std::map<std::string, std::string>{});
    for (const char* t : {"0", "0.5", "0.25"}) std::filesystem::create_directory(c.root() / t);
    ArgList args("tool", "a tool", {}, true);
    const std::string root = c.root().string();
    std::vector<std::string> argvText{"tool", "-case", root, "-latestTime"};
    std::vector<char*> argv;
    for (auto& s : argvText) argv.push_back(s.data());
    ASSERT_TRUE(args.parse(static_cast<int>(argv.size()), argv.data()));
    EXPECT_EQ(args.casePath(), c.root());
    EXPECT_EQ(names(args.selectTimes(c.get())), (std::vector<std::string>{"0.5"}));

    ArgList strict("tool", "a tool");
    std::vector<std::string> badText{"tool", "-lastTime"};
    std::vector<char*> bad;
    for (auto& s : badText) bad.push_back(s.data());
    try {
        strict.parse(static_cast<int>(bad.size()), bad.data());
        FAIL();
    } catch (const Error& e) { EXPECT_NE(std::string(e.what()).find("unknown option '-lastTime'"), std::string::npos); }
}
