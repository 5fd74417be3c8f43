#include "dictionary/Dictionary.hpp"

#include "core/EtcFiles.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace sph {

namespace {

int lineOf(const YAML::Node& node) {
    if (!node.IsDefined()) return 0;
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? 0 : mark.line + 1;
}

std::string locate(const std::string& file, const YAML::Node& node, const YAML::Node& parent, const std::string& path) {
    int line = lineOf(node);
    if (line == 0) line = lineOf(parent);
    std::string where = file;
    if (line > 0) where += ":" + std::to_string(line);
    if (!path.empty()) where += ": '" + path + "'";
    return where;
}

std::string joinPath(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string describe(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a dictionary";
    return "nothing";
}

// An interval "(a, b]", with inf for an unbounded end
struct Interval {
    Real lo, hi;
    bool loOpen, hiOpen;
    std::string text;
    bool contains(Real v) const { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); }
};

Interval parseInterval(const std::string& text) {
    Interval r{0, 0, false, false, text};
    std::string s = text;
    if (s.size() < 5 || (s.front() != '(' && s.front() != '[') || (s.back() != ')' && s.back() != ']'))
        fail("schema error: range '" + text + "' is not of the form \"(a, b]\"");
    r.loOpen = s.front() == '(';
    r.hiOpen = s.back() == ')';
    const auto comma = s.find(',');
    auto number = [&](std::string t) {
        t.erase(0, t.find_first_not_of(' '));
        t.erase(t.find_last_not_of(' ') + 1);
        if (t == "inf") return std::numeric_limits<Real>::infinity();
        if (t == "-inf") return -std::numeric_limits<Real>::infinity();
        return static_cast<Real>(std::stod(t));
    };
    r.lo = number(s.substr(1, comma - 1));
    r.hi = number(s.substr(comma + 1, s.size() - comma - 2));
    return r;
}

// Checks a parsed document against a schema, in place: defaults are inserted into the
// document so that the nodes read from the file keep their line numbers.
class Checker {
public:
    Checker(std::string file, YAML::Node schemaRoot) : file_(std::move(file)), root_(std::move(schemaRoot)) {}

    YAML::Node resolve(const YAML::Node& spec) const {
        if (spec["ref"]) {
            const std::string name = spec["ref"].as<std::string>();
            const YAML::Node target = root_["definitions"][name];
            if (!target) fail("schema error: no definition '" + name + "'");
            return target;
        }
        return spec;
    }

    void check(YAML::Node& value, const YAML::Node& specIn, const YAML::Node& parent, const std::string& path) {
        const YAML::Node spec = resolve(specIn);
        const std::string type = spec["type"].as<std::string>();
        auto bad = [&](const std::string& expected) {
            fail(locate(file_, value, parent, path) + ": expected " + expected + ", found " + describe(value));
        };
        if (type == "scalar" || type == "integer") {
            if (!value.IsScalar()) bad(type == "scalar" ? "a number" : "an integer");
            Real v = 0;
            try {
                v = type == "scalar" ? value.as<Real>() : static_cast<Real>(value.as<long>());
            } catch (const YAML::Exception&) { bad(type == "scalar" ? "a number" : "an integer"); }
            if (!std::isfinite(v)) bad("a finite number");
            if (spec["range"]) {
                const Interval range = parseInterval(spec["range"].as<std::string>());
                if (!range.contains(v))
                    fail(locate(file_, value, parent, path) + ": value " + value.Scalar() +
                         " is out of range: expected a value in " + range.text + unitSuffix(spec));
            }
        } else if (type == "word") {
            if (!value.IsScalar()) bad("a word");
            if (spec["choices"]) checkChoice(value.Scalar(), spec["choices"], value, parent, path);
        } else if (type == "bool") {
            bool b;
            if (!value.IsScalar() || !YAML::convert<bool>::decode(value, b)) bad("true or false");
        } else if (type == "vector" || type == "scalarList") {
            const std::string what = type == "vector" ? "a vector such as [1, 0]" : "a list of numbers";
            if (!value.IsSequence()) bad(what);
            if (type == "vector" && (value.size() < 1 || value.size() > 3)) bad("1 to 3 components");
            for (std::size_t i = 0; i < value.size(); ++i) {
                try {
                    const Real v = value[i].as<Real>();
                    if (!std::isfinite(v)) bad(what + " of finite numbers");
                } catch (const YAML::Exception&) { bad(what); }
            }
        } else if (type == "scalarOrList") {  // a number, or a list of numbers
            const YAML::Node spec1 =
                YAML::Load(spec["range"] ? "{type: scalar, range: \"" + spec["range"].as<std::string>() + "\"}"
                                         : std::string("{type: scalar}"));
            if (value.IsScalar()) {
                check(value, spec1, parent, path);
            } else {
                if (!value.IsSequence() || value.size() == 0) bad("a number or a list of numbers");
                for (std::size_t i = 0; i < value.size(); ++i) {
                    YAML::Node element = value[i];
                    check(element, spec1, value, path + "[" + std::to_string(i) + "]");
                }
            }
        } else if (type == "scalarOrNone") {  // a number, or the word none (switched off)
            if (!(value.IsScalar() && value.Scalar() == "none")) {
                if (!value.IsScalar()) bad("a number or none");
                const YAML::Node spec1 =
                    YAML::Load(spec["range"] ? "{type: scalar, range: \"" + spec["range"].as<std::string>() + "\"}"
                                             : std::string("{type: scalar}"));
                check(value, spec1, parent, path);
            }
        } else if (type == "wordList") {
            if (!value.IsSequence()) bad("a list of words such as [pressure, velocity]");
            for (std::size_t i = 0; i < value.size(); ++i)
                if (!value[i].IsScalar())
                    fail(locate(file_, value[i], value, path + "[" + std::to_string(i) + "]") + ": expected a word");
        } else if (type == "vectorList") {
            if (!value.IsSequence()) bad("a list of vectors such as [[0, 0], [1, 0]]");
            static const YAML::Node vectorSpec = YAML::Load("{type: vector}");
            for (std::size_t i = 0; i < value.size(); ++i) {
                YAML::Node element = value[i];
                check(element, vectorSpec, value, path + "[" + std::to_string(i) + "]");
            }
        } else if (type == "dict") {
            checkDict(value, spec["keys"], parent, path, {});
        } else if (type == "select") {
            if (!value.IsMap()) bad("a dictionary with a 'type' key");
            std::vector<std::string> typeNames;
            for (const auto& t : spec["types"]) typeNames.push_back(t.first.as<std::string>());
            if (!value["type"])
                fail(locate(file_, value, parent, path) + ": missing required key 'type': expected one of " +
                     joinWords(typeNames));
            YAML::Node typeNode = value["type"];
            checkChoice(typeNode.Scalar(), spec["types"], typeNode, value, joinPath(path, "type"));
            checkDict(value, spec["types"][typeNode.Scalar()]["keys"], parent, path, {"type"});
        } else if (type == "settings") {  // file.key[.key ...] -> any value (sphStudy's variants)
            if (value.IsNull()) value = YAML::Node(YAML::NodeType::Map);
            if (!value.IsMap()) bad("a dictionary of settings such as {sphSchemes.kernel: cubicSpline}");
            for (const auto& kv : value) {
                const std::string key = kv.first.as<std::string>();
                if (key.find('.') == std::string::npos || key.front() == '.' || key.back() == '.' ||
                    key.find("..") != std::string::npos)
                    fail(locate(file_, kv.first, value, joinPath(path, key)) +
                         ": expected a dictionary file and key path such as sphSchemes.kernel or controlDict.CFL");
            }
        } else if (type == "list") {
            if (!value.IsSequence()) bad("a list");
            for (std::size_t i = 0; i < value.size(); ++i) {
                YAML::Node element = value[i];
                check(element, spec["element"], value, path + "[" + std::to_string(i) + "]");
            }
        } else {
            fail("schema error: unknown type '" + type + "' at " + path);
        }
    }

    void checkDict(YAML::Node& value, const YAML::Node& keys, const YAML::Node& parent, const std::string& path,
                   const std::vector<std::string>& extraKeys) {
        if (value.IsNull()) value = YAML::Node(YAML::NodeType::Map);
        if (!value.IsMap())
            fail(locate(file_, value, parent, path) + ": expected a dictionary, found " + describe(value));
        std::vector<std::string> valid = extraKeys;
        for (const auto& k : keys) valid.push_back(k.first.as<std::string>());
        std::map<std::string, YAML::Node> seen;
        for (const auto& kv : value) {
            const std::string key = kv.first.as<std::string>();
            if (auto first = seen.find(key); first != seen.end())
                fail(locate(file_, kv.first, value, joinPath(path, key)) + ": key given twice (first at line " +
                     std::to_string(lineOf(first->second)) + ")");
            seen[key] = kv.first;
            bool known = false;
            for (const auto& v : valid) known = known || v == key;
            if (!known) {
                std::string message = locate(file_, kv.first, value, joinPath(path, key)) + ": unknown key";
                const std::string closest = closestMatch(key, valid);
                if (!closest.empty()) message += "; did you mean '" + closest + "'?";
                message += " Valid keys: " + joinWords(valid);
                fail(message);
            }
        }
        for (const auto& k : keys) {
            const std::string key = k.first.as<std::string>();
            // a key that refers to a definition keeps its own required/optional/default/doc
            YAML::Node spec = YAML::Clone(resolve(k.second));
            for (const char* flag : {"required", "optional", "default", "doc"})
                if (k.second[flag]) spec[flag] = k.second[flag];
            if (value[key]) {
                YAML::Node child = value[key];
                check(child, k.second, value, joinPath(path, key));
            } else if (spec["default"]) {
                YAML::Node child = YAML::Clone(spec["default"]);
                check(child, k.second, value, joinPath(path, key));
                value[key] = child;
            } else if (spec["required"] && spec["required"].as<bool>()) {
                std::string message =
                    locate(file_, value, parent, path.empty() ? "" : path) + ": missing required key '" + key + "'";
                if (spec["doc"]) message += " (" + spec["doc"].as<std::string>() + unitSuffix(spec) + ")";
                fail(message);
            } else if (spec["type"].as<std::string>() == "dict" && !(spec["optional"] && spec["optional"].as<bool>())) {
                YAML::Node child(YAML::NodeType::Map);
                check(child, k.second, value, joinPath(path, key));
                value[key] = child;
            } else if (!(spec["optional"] && spec["optional"].as<bool>())) {
                fail("schema error: key '" + joinPath(path, key) +
                     "' has no default and is neither required nor optional");
            }
        }
    }

private:
    static std::string unitSuffix(const YAML::Node& spec) {
        return spec["unit"] ? " " + spec["unit"].as<std::string>() : "";
    }
    static std::string joinWords(const std::vector<std::string>& words) {
        std::string s;
        for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
        return s;
    }
    void checkChoice(const std::string& word, const YAML::Node& choices, const YAML::Node& node,
                     const YAML::Node& parent, const std::string& path) const {
        std::vector<std::string> names;
        if (choices.IsSequence())
            for (const auto& c : choices) names.push_back(c.as<std::string>());
        else
            for (const auto& c : choices) names.push_back(c.first.as<std::string>());
        for (const auto& n : names)
            if (n == word) return;
        fail(locate(file_, node, parent, path) + ": unknown choice '" + word + "'; did you mean '" +
             closestMatch(word, names) + "'? Expected one of " + joinWords(names));
    }

    std::string file_;
    YAML::Node root_;
};

std::map<std::string, YAML::Node>& schemaCache() {
    static std::map<std::string, YAML::Node> cache;
    return cache;
}

}  // namespace

YAML::Node Dictionary::schema(const std::string& schemaName) {
    auto& cache = schemaCache();
    if (auto it = cache.find(schemaName); it != cache.end()) return it->second;
    const fs::path file = etcDir() / "caseDicts" / (schemaName + ".yaml");
    if (!fs::exists(file)) fail("no schema for dictionary '" + schemaName + "' (expected " + file.string() + ")");
    YAML::Node node;
    try {
        node = YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) { fail(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg); }
    cache[schemaName] = node;
    return node;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& schemaName, const std::string& fileName) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        fail(fileName + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
             ": malformed YAML: " + e.msg);
    }
    if (!root.IsNull() && !root.IsMap())
        fail(fileName + ":" + std::to_string(lineOf(root)) + ": expected a dictionary of 'key: value' entries, found " +
             describe(root));
    const YAML::Node spec = schema(schemaName);
    Checker checker(fileName, spec);
    checker.checkDict(root, spec["keys"], YAML::Node(), "", {});
    return Dictionary(std::make_shared<Source>(Source{fileName}), root, "");
}

Dictionary Dictionary::read(const fs::path& file, const std::string& schemaName) {
    std::ifstream in(file);
    if (!in) fail("cannot open " + file.string() + ": the case needs this file (" + schemaName + ")");
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), schemaName, file.string());
}

Dictionary::Dictionary(std::shared_ptr<const Source> source, YAML::Node node, std::string path)
    : source_(std::move(source)), node_(std::move(node)), path_(std::move(path)) {}

std::string Dictionary::keyPath(const std::string& key) const { return joinPath(path_, key); }

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> k;
    for (const auto& kv : node_) k.push_back(kv.first.as<std::string>());
    return k;
}

bool Dictionary::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node Dictionary::entry(const std::string& key) const {
    const YAML::Node n = node_[key];
    if (!n) error(key, "missing key");
    return n;
}

std::string Dictionary::where(const std::string& key) const {
    const YAML::Node n = key.empty() ? node_ : node_[key];
    return locate(file(), n, node_, key.empty() ? path_ : keyPath(key));
}

void Dictionary::error(const std::string& key, const std::string& message) const { fail(where(key) + ": " + message); }

Real Dictionary::scalar(const std::string& key) const { return entry(key).as<Real>(); }
long Dictionary::integer(const std::string& key) const { return entry(key).as<long>(); }
std::string Dictionary::word(const std::string& key) const { return entry(key).as<std::string>(); }
bool Dictionary::boolean(const std::string& key) const { return entry(key).as<bool>(); }

std::vector<std::string> Dictionary::wordList(const std::string& key) const {
    return entry(key).as<std::vector<std::string>>();
}

std::vector<Real> Dictionary::scalarList(const std::string& key) const { return entry(key).as<std::vector<Real>>(); }

bool Dictionary::isList(const std::string& key) const { return entry(key).IsSequence(); }

bool Dictionary::isNone(const std::string& key) const {
    if (!has(key)) return false;
    const YAML::Node value = entry(key);
    return value.IsScalar() && value.Scalar() == "none";
}

template <int D>
Vec<D> Dictionary::vector(const std::string& key) const {
    const std::vector<Real> v = scalarList(key);
    if (static_cast<int>(v.size()) != D)
        error(key, "expected a vector of " + std::to_string(D) + " components for a " + std::to_string(D) +
                       "D case, found " + std::to_string(v.size()));
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = v[d];
    return r;
}
template <int D>
std::vector<Vec<D>> Dictionary::vectorList(const std::string& key) const {
    const YAML::Node n = entry(key);
    std::vector<Vec<D>> r;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const auto v = n[i].as<std::vector<Real>>();
        if (static_cast<int>(v.size()) != D)
            fail(locate(file(), n[i], n, keyPath(key) + "[" + std::to_string(i) + "]") + ": expected " +
                 std::to_string(D) + " components for a " + std::to_string(D) + "D case, found " +
                 std::to_string(v.size()));
        r.push_back(Eigen::Map<const Vec<D>>(v.data()));
    }
    return r;
}
template std::vector<Vec<1>> Dictionary::vectorList<1>(const std::string&) const;
template std::vector<Vec<2>> Dictionary::vectorList<2>(const std::string&) const;
template std::vector<Vec<3>> Dictionary::vectorList<3>(const std::string&) const;
template Vec<1> Dictionary::vector<1>(const std::string&) const;
template Vec<2> Dictionary::vector<2>(const std::string&) const;
template Vec<3> Dictionary::vector<3>(const std::string&) const;

Dictionary Dictionary::subDict(const std::string& key) const { return Dictionary(source_, entry(key), keyPath(key)); }

std::vector<std::pair<std::string, YAML::Node>> Dictionary::settings(const std::string& key) const {
    std::vector<std::pair<std::string, YAML::Node>> r;
    for (const auto& kv : entry(key)) r.emplace_back(kv.first.as<std::string>(), kv.second);
    return r;
}

std::vector<Dictionary> Dictionary::list(const std::string& key) const {
    const YAML::Node n = entry(key);
    std::vector<Dictionary> r;
    for (std::size_t i = 0; i < n.size(); ++i)
        r.push_back(Dictionary(source_, n[i], keyPath(key) + "[" + std::to_string(i) + "]"));
    return r;
}

}  // namespace sph
