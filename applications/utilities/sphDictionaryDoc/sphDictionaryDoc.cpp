// Description
//     Prints the reference of every case dictionary key (Markdown), from the schemas in
//     etc/caseDicts, and the attributes a particle file's sets carry (particles/SetAttributes.hpp).
//     etc/doc/dictionaries.md is this output; a test keeps the two equal.

#include "case/Application.hpp"
#include "core/EtcFiles.hpp"
#include "dictionary/Dictionary.hpp"
#include "particles/SetAttributes.hpp"

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
    sph::ArgList args("sphDictionaryDoc", "Prints the reference of every case dictionary key (Markdown).");
    return sph::runApplication(args, argc, argv, [](const sph::ArgList&) {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(sph::etcDir() / "caseDicts"))
            if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
        std::sort(names.begin(), names.end());
        std::cout << "# Case dictionaries\n\n"
                     "Every key of every case dictionary, with its type, SI unit, default and allowed values.\n"
                     "Generated from the schemas in `etc/caseDicts/` by `sphDictionaryDoc > etc/doc/dictionaries.md`;\n"
                     "the test `dictionaryReferenceUpToDate` fails when this page and the schemas differ.\n"
                     "A key marked optional may be left out; its description says what its absence means.\n\n";
        for (const auto& name : names) std::cout << sph::documentSchema(name);
        std::cout << "## Particle set attributes\n\n"
                     "Numbers constant over a particle set, in its particle file's field data beside `TimeValue`,\n"
                     "`dimension`, `setKind`, `fieldUnits` and `runId`; written by sphGenerate and sphSolve. A file\n"
                     "with an attribute not listed here, or of another length, is refused with its name.\n\n"
                     "| attribute | length | meaning |\n|---|---|---|\n";
        for (const sph::AttributeName& a : sph::knownAttributes())
            std::cout << "| `" << a.name << "` | " << sph::describeAttributeLength(a) << " | " << a.meaning << " |\n";
    });
}
