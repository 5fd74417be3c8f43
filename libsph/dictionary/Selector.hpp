#pragma once
// Description
//     Run-time selection of an open-ended family (function objects, body motions,
//     integrators, ...), as OpenFOAM's run-time selection tables: each type registers its
//     name and maker from its own file,
//         const Selector<Base, Args...>::Add<Derived> added("name");
//     (Derived constructed from Args...), and New(dict, args...) makes the one named by the
//     dictionary's `type`. The schema (etc/caseDicts) lists the same names; a unit test
//     (tests/unit/dictionary/selectorTest.cpp) checks that each family's schema choices equal its
//     registered names, so the two cannot drift.

#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

template <class Base, class... Args>
class Selector {
public:
    using Maker = std::function<std::unique_ptr<Base>(Args...)>;

    //- Registers a maker under a name (at load time, from the type's own file)
    struct Register {
        Register(const std::string& name, Maker make) { table().emplace(name, std::move(make)); }
    };
    template <class Derived>
    struct Add : Register {
        explicit Add(const std::string& name)
            : Register(name, [](Args... args) { return std::make_unique<Derived>(std::forward<Args>(args)...); }) {}
    };

    //- The type named by the word dict[key] (`type`, or the key of a word choice), made
    //  from args; an unknown name: an error naming the dictionary and key, the closest name
    //  and the registered ones
    static std::unique_ptr<Base> New(const Dictionary& dict, const std::string& key, Args... args) {
        const std::string type = dict.word(key);
        const auto found = table().find(type);
        if (found == table().end()) {
            std::string list;
            for (const auto& name : names()) list += (list.empty() ? "" : ", ") + name;
            dict.error(key, "unknown type '" + type + "'; did you mean '" + closestMatch(type, names()) +
                                "'? (one of " + list + ")");
        }
        return found->second(std::forward<Args>(args)...);
    }
    //- The registered type of that name, made from args (name one that has(), or it is an
    //  error naming no dictionary)
    static std::unique_ptr<Base> make(const std::string& type, Args... args) {
        const auto found = table().find(type);
        if (found == table().end())
            fail("no type '" + type + "' registered; did you mean '" + closestMatch(type, names()) + "'?");
        return found->second(std::forward<Args>(args)...);
    }
    static bool has(const std::string& type) { return table().count(type) != 0; }
    //- The registered names, sorted
    static std::vector<std::string> names() {
        std::vector<std::string> n;
        for (const auto& entry : table()) n.push_back(entry.first);
        return n;
    }

private:
    static std::map<std::string, Maker>& table() {
        static std::map<std::string, Maker> t;
        return t;
    }
};

//- Registers T<1>, T<2>, T<3> under one name in the selection tables SelectorOf<1..3> of a
//  family templated on the dimension (function objects, integrators, wall boundaries)
template <template <int> class SelectorOf, template <int> class T>
struct AddInEveryDimension {
    explicit AddInEveryDimension(const std::string& name) : one(name), two(name), three(name) {}
    typename SelectorOf<1>::template Add<T<1>> one;
    typename SelectorOf<2>::template Add<T<2>> two;
    typename SelectorOf<3>::template Add<T<3>> three;
};

}  // namespace sph
