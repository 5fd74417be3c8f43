// Description
//     Writes the reference page of a dictionary from its schema: one table row per key.

#include "dictionary/Dictionary.hpp"

#include <sstream>

namespace sph {

namespace {

std::string inlineYaml(const YAML::Node& node) {
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
}

struct Writer {
    const YAML::Node root;
    std::ostringstream out;

    YAML::Node resolve(const YAML::Node& spec) const {
        return spec["ref"] ? root["definitions"][spec["ref"].as<std::string>()] : spec;
    }

    void row(const std::string& key, const YAML::Node& specIn) {
        const YAML::Node spec = resolve(specIn);
        const std::string type = spec["type"].as<std::string>();
        std::string fallback = "optional";
        if (spec["default"])
            fallback = "`" + inlineYaml(spec["default"]) + "`";
        else if (spec["required"] && spec["required"].as<bool>())
            fallback = "**required**";
        std::string allowed;
        if (spec["range"]) allowed = "in " + spec["range"].as<std::string>();
        if (spec["choices"]) allowed = "one of " + inlineYaml(spec["choices"]);
        if (type == "select") {
            allowed = "`type`: ";
            bool first = true;
            for (const auto& t : spec["types"]) {
                allowed += (first ? "" : ", ") + t.first.as<std::string>();
                first = false;
            }
        }
        std::string doc = spec["doc"] ? spec["doc"].as<std::string>() : "";
        for (auto& c : doc)
            if (c == '\n') c = ' ';
        out << "| `" << key << "` | " << type << " | " << (spec["unit"] ? spec["unit"].as<std::string>() : "") << " | "
            << fallback << " | " << allowed << " | " << doc << " |\n";
        if (type == "dict") keys(key + ".", spec["keys"]);
        if (type == "list") {
            const YAML::Node element = resolve(spec["element"]);
            if (element["type"].as<std::string>() == "dict") keys(key + "[i].", element["keys"]);
            if (element["type"].as<std::string>() == "select") selectTypes(key + "[i]", element);
        }
        if (type == "select") selectTypes(key, spec);
    }

    void selectTypes(const std::string& prefix, const YAML::Node& spec) {
        for (const auto& t : spec["types"]) {
            const std::string name = t.first.as<std::string>();
            out << "| `" << prefix << "` *type " << name << "* | | | | | "
                << (t.second["doc"] ? t.second["doc"].as<std::string>() : "") << " |\n";
            keys(prefix + ".", t.second["keys"]);
        }
    }

    void keys(const std::string& prefix, const YAML::Node& specs) {
        for (const auto& k : specs) row(prefix + k.first.as<std::string>(), k.second);
    }
};

}  // namespace

std::string documentSchema(const std::string& schemaName) {
    const YAML::Node root = Dictionary::schema(schemaName);
    Writer w{root, {}};
    w.out << "### " << schemaName << "\n\n";
    if (root["description"]) w.out << root["description"].as<std::string>() << "\n\n";
    w.out << "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
    w.keys("", root["keys"]);
    w.out << "\n";
    return w.out.str();
}

}  // namespace sph
