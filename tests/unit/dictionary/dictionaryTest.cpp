// The dictionary checks: every error names the file, the line and the key, and says what is
// expected; defaults from etc/caseDicts fill what a file leaves out.

#include "dictionary/Dictionary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using sph::Dictionary;
using testing::HasSubstr;

namespace {

std::string errorOf(const std::string& text, const std::string& schema = "sphGenerateDict") {
    try {
        Dictionary::parse(text, schema, "case/system/" + schema);
    } catch (const sph::Error& e) { return e.what(); }
    return "no error";
}

const std::string fluid = "fluid:\n  - shape: {type: box, min: [0, 0], max: [1, 1]}\n";

}  // namespace

TEST(dictionary, defaultsAreFilledIn) {
    const Dictionary d = Dictionary::parse("dx: 0.1\n" + fluid, "sphGenerateDict", "f");
    EXPECT_EQ(d.integer("dimension"), 2);
    EXPECT_EQ(d.word("lattice"), "cartesian");
    EXPECT_EQ(d.list("fluid")[0].word("name"), "fluid");
    EXPECT_TRUE(d.list("bodies").empty());
    EXPECT_FALSE(d.has("tank"));
    const Dictionary p = Dictionary::parse("rho0: 1000\nc0: 10\ngravity: [0, -9.81]\n", "fluidProperties", "f");
    EXPECT_EQ(p.subDict("equationOfState").word("type"), "tait");
    EXPECT_EQ(p.subDict("equationOfState").scalar("gamma"), 7.0);
    EXPECT_EQ(p.scalar("nu"), 0.0);
}

TEST(dictionary, givenValuesOverrideDefaults) {
    const Dictionary d = Dictionary::parse("kernel: quinticSpline\nhdx: 1.0\n", "sphSchemes", "f");
    EXPECT_EQ(d.word("kernel"), "quinticSpline");
    EXPECT_EQ(d.scalar("hdx"), 1.0);
}

TEST(dictionary, malformedYamlGivesFileAndLine) {
    const std::string e = errorOf("dx: 0.1\nfluid: [\n  {type: box\n");
    EXPECT_THAT(e, HasSubstr("case/system/sphGenerateDict:"));
    EXPECT_THAT(e, HasSubstr("malformed YAML"));
    const std::string e2 = errorOf("dx: 0.1\n  lattice: x\n bad");
    EXPECT_THAT(e2, HasSubstr("case/system/sphGenerateDict:2"));
}

TEST(dictionary, unknownKeyNamesClosestValidKey) {
    const std::string e = errorOf("dx: 0.1\nlatice: cartesian\n" + fluid);
    EXPECT_THAT(e, HasSubstr("case/system/sphGenerateDict:2: 'latice': unknown key"));
    EXPECT_THAT(e, HasSubstr("did you mean 'lattice'?"));
}

TEST(dictionary, unknownNestedKeyGivesItsPath) {
    const std::string e = errorOf("dx: 0.1\nfluid:\n  - shape: {type: box, min: [0, 0], maxx: [1, 1]}\n");
    EXPECT_THAT(e, HasSubstr(":3: 'fluid[0].shape.maxx': unknown key; did you mean 'max'?"));
}

TEST(dictionary, missingRequiredKeySaysWhatIsExpected) {
    EXPECT_THAT(errorOf(fluid), HasSubstr("missing required key 'dx' (particle spacing of the lattice m)"));
    EXPECT_THAT(errorOf("dx: 0.1\nfluid:\n  - shape: {type: box, min: [0, 0]}\n"),
                HasSubstr("'fluid[0].shape': missing required key 'max'"));
    EXPECT_THAT(errorOf("dx: 0.1\nfluid:\n  - shape: {min: [0, 0]}\n"),
                HasSubstr("missing required key 'type': expected one of box, circle, polygon, wedge"));
}

TEST(dictionary, valueOutOfRange) {
    EXPECT_THAT(errorOf("dx: -0.1\n" + fluid),
                HasSubstr(":1: 'dx': value -0.1 is out of range: expected a value in (0, inf) m"));
    EXPECT_THAT(errorOf("dx: 0.1\ndimension: 4\n" + fluid), HasSubstr("'dimension': value 4 is out of range"));
    EXPECT_THAT(errorOf("dx: 0.1\nfluid:\n  - shape: {type: wedge, keel: [0, 0], breadth: 1, deadrise: 90}\n"),
                HasSubstr("'fluid[0].shape.deadrise': value 90 is out of range: expected a value in (0, 90) deg"));
}

TEST(dictionary, wrongTypeAndUnknownChoice) {
    EXPECT_THAT(errorOf("dx: small\n" + fluid), HasSubstr("'dx': expected a number, found 'small'"));
    EXPECT_THAT(errorOf("dx: 0.1\ndimension: 2.5\n" + fluid), HasSubstr("'dimension': expected an integer"));
    EXPECT_THAT(errorOf("dx: 0.1\nlattice: cartesain\n" + fluid),
                HasSubstr("unknown choice 'cartesain'; did you mean 'cartesian'?"));
    EXPECT_THAT(errorOf("dx: 0.1\nfluid:\n  - shape: {type: bx, min: [0, 0], max: [1, 1]}\n"),
                HasSubstr("'fluid[0].shape.type': unknown choice 'bx'; did you mean 'box'?"));
    EXPECT_THAT(errorOf("dx: 0.1\nfluid: {a: 1}\n"), HasSubstr("'fluid': expected a list"));
    EXPECT_THAT(errorOf("kernel: cubicSpline\nhdx: [1]\n", "sphSchemes"),
                HasSubstr("'hdx': expected a number, found a list"));
    EXPECT_THAT(errorOf("- a\n- b\n"), HasSubstr("expected a dictionary of 'key: value' entries"));
}

TEST(dictionary, consumerChecksNameTheKey) {
    const Dictionary p = Dictionary::parse("rho0: 1000\nc0: 10\ngravity: [0, 0, -9.81]\n", "fluidProperties", "props");
    try {
        p.vector<2>("gravity");
        FAIL() << "expected an error";
    } catch (const sph::Error& e) {
        EXPECT_THAT(std::string(e.what()),
                    HasSubstr("props:3: 'gravity': expected a vector of 2 components for a 2D case, found 3"));
    }
    EXPECT_EQ(p.vector<3>("gravity")[2], -9.81);
}

TEST(dictionary, referenceDocumentsEveryKey) {
    const std::string doc = sph::documentSchema("sphGenerateDict");
    for (const char* key : {"`dx`", "`fluid[i].shape`", "`tank.openTop`", "`bodies[i].referencePoint`", "deadrise"})
        EXPECT_THAT(doc, HasSubstr(key));
    EXPECT_THAT(sph::documentSchema("fluidProperties"), HasSubstr("| `c0` | scalar | m/s | **required** |"));
}

TEST(dictionary, keyGivenTwiceIsAnError) {
    EXPECT_THAT(errorOf("dx: 0.1\n" + fluid + "dx: 0.2\n"), HasSubstr(":4: 'dx': key given twice (first at line 1)"));
}
