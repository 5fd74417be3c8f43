#pragma once
// Description
//     A case dictionary: a YAML file checked against its schema in etc/caseDicts/<name>.yaml.
//     The schema is the one place where each key is declared, with its type, unit, default,
//     allowed range or choices and documentation. Reading a file
//       - reports a malformed file with file and line,
//       - rejects an unknown key, naming the closest valid key,
//       - rejects a missing required key or a value of the wrong type or out of range,
//         saying what is expected,
//       - fills in the defaults of every key the file leaves out.
//     Values are then read by typed accessors; a value's consumer can still reject it
//     (e.g. a vector of the wrong length) with error(), which names file, line and key.
//
// Schema language (etc/caseDicts/*.yaml)
//     description: one line on the file
//     keys:        map key -> spec
//     definitions: named specs, used as {ref: name}
//     spec keys: type (scalar | integer | word | bool | vector | vectorList | scalarList | scalarOrList | scalarOrNone | wordList | dict |
//                list | select | settings: file.key paths to any value),
//                doc, unit, default, required, optional, range ("(0, inf)", "[0, 90)"),
//                choices (word), keys (dict), element (list), types (select: map of
//                type name -> {doc, keys}; the value's `type` key picks one).

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary {
public:
    //- Read file and check it against the schema etc/caseDicts/<schemaName>.yaml
    static Dictionary read(const std::filesystem::path& file, const std::string& schemaName);

    //- Check YAML text, reported as coming from fileName, against a schema
    static Dictionary parse(const std::string& text, const std::string& schemaName, const std::string& fileName);

    //- The schema etc/caseDicts/<schemaName>.yaml
    static YAML::Node schema(const std::string& schemaName);

    const std::string& file() const { return source_->file; }
    //- Key path of this dictionary from the file's root ("" at the root)
    const std::string& path() const { return path_; }
    //- Keys present (given or defaulted)
    std::vector<std::string> keys() const;
    bool has(const std::string& key) const;

    Real scalar(const std::string& key) const;
    long integer(const std::string& key) const;
    std::string word(const std::string& key) const;
    bool boolean(const std::string& key) const;
    std::vector<Real> scalarList(const std::string& key) const;
    //- Whether the value is a list (a scalarOrList key: a number or a list of numbers)
    bool isList(const std::string& key) const;
    //- Whether the value is the word none (a scalarOrNone key switched off)
    bool isNone(const std::string& key) const;
    std::vector<std::string> wordList(const std::string& key) const;
    template <int D>
    Vec<D> vector(const std::string& key) const;
    template <int D>
    std::vector<Vec<D>> vectorList(const std::string& key) const;
    Dictionary subDict(const std::string& key) const;
    std::vector<Dictionary> list(const std::string& key) const;
    //- A settings key's entries: each key path ("sphSchemes.kernel") with its value
    std::vector<std::pair<std::string, YAML::Node>> settings(const std::string& key) const;

    //- "file:line: 'path.key'" for messages
    std::string where(const std::string& key = "") const;
    //- Throw an Error about key, located as where(key)
    [[noreturn]] void error(const std::string& key, const std::string& message) const;

private:
    struct Source {
        std::string file;
    };
    Dictionary(std::shared_ptr<const Source> source, YAML::Node node, std::string path);
    YAML::Node entry(const std::string& key) const;
    std::string keyPath(const std::string& key) const;

    std::shared_ptr<const Source> source_;
    YAML::Node node_;
    std::string path_;
};

//- Markdown reference of every key of a schema (key, type, unit, default, description)
std::string documentSchema(const std::string& schemaName);

}  // namespace sph
