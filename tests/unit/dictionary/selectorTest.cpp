// The run-time selection tables: each family's registered names are exactly the choices its
// schema (etc/caseDicts) offers, so that no name a dictionary may hold lacks its type and no
// type is unreachable; and an unknown name is refused naming the key and the closest name.

#include "bodies/BodyMotion.hpp"
#include "boundaries/WallBoundary.hpp"
#include "core/Error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "integrators/Integrator.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>

using namespace sph;

namespace {

YAML::Node schema(const std::string& name) { return YAML::LoadFile(SPH_SOURCE_DIR "/etc/caseDicts/" + name + ".yaml"); }

std::vector<std::string> sorted(std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
}

std::vector<std::string> typesOf(const YAML::Node& select) {
    std::vector<std::string> names;
    for (const auto& t : select["types"]) names.push_back(t.first.as<std::string>());
    return sorted(names);
}

template <class S>
void expectFamily(const std::vector<std::string>& choices) {
    ASSERT_FALSE(choices.empty()) << "the schema lists no choices";
    EXPECT_EQ(sorted(S::names()), choices);
}

}  // namespace

TEST(selector, functionObjectsAreTheSchemasTypes) {
    const auto types = typesOf(schema("controlDict")["keys"]["functions"]["element"]);
    expectFamily<FunctionObjectSelector<1>>(types);
    expectFamily<FunctionObjectSelector<2>>(types);
    expectFamily<FunctionObjectSelector<3>>(types);
}

TEST(selector, bodyMotionsAreTheSchemasTypes) {
    const auto types = typesOf(schema("bodies")["keys"]["bodies"]["element"]["keys"]["motion"]);
    expectFamily<BodyMotionSelector<1>>(types);
    expectFamily<BodyMotionSelector<2>>(types);
    expectFamily<BodyMotionSelector<3>>(types);
}

TEST(selector, prescribedTurnsAreTheSchemasTypes) {
    expectFamily<AngularMotionSelector>(typesOf(schema("bodies")["definitions"]["rotation"]));
}

TEST(selector, wallBoundariesAreTheSchemasTypes) {
    const auto types = typesOf(schema("sphSchemes")["keys"]["wallBoundary"]);
    expectFamily<WallBoundarySelector<1>>(types);
    expectFamily<WallBoundarySelector<2>>(types);
    expectFamily<WallBoundarySelector<3>>(types);
}

TEST(selector, integratorsAreTheSchemasChoices) {
    const auto choices = sorted(schema("sphSchemes")["keys"]["integrator"]["choices"].as<std::vector<std::string>>());
    expectFamily<IntegratorSelector<1>>(choices);
    expectFamily<IntegratorSelector<2>>(choices);
    expectFamily<IntegratorSelector<3>>(choices);
}

namespace {
struct Shape {
    virtual ~Shape() = default;
};
struct Round : Shape {
    explicit Round(int) {}
};
struct Square : Shape {
    explicit Square(int) {}
};
using ShapeSelector = Selector<Shape, int>;
const ShapeSelector::Add<Round> round("roundShape");
const ShapeSelector::Add<Square> square("squareShape");
}  // namespace

TEST(selector, makesTheNamedTypeAndRefusesAnUnknownNameWithTheClosestAndTheRegisteredOnes) {
    auto entry = [](const std::string& name) {
        return Dictionary::parse("bodies:\n  - name: " + name + "\n    motion: {type: fixed}\n", "bodies",
                                 "constant/bodies")
            .list("bodies")[0];
    };
    EXPECT_NE(dynamic_cast<Square*>(ShapeSelector::New(entry("squareShape"), "name", 1).get()), nullptr);
    try {
        ShapeSelector::New(entry("rundShape"), "name", 1);
        FAIL() << "an unknown name was made";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("constant/bodies"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'roundShape'"), std::string::npos) << m;
        EXPECT_NE(m.find("roundShape, squareShape"), std::string::npos) << m;
    }
}
