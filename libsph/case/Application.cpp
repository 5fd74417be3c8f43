#include "case/Application.hpp"

#include "core/Error.hpp"

#include <iostream>

namespace sph {

int runApplication(ArgList& args, int argc, char** argv, const std::function<void(const ArgList&)>& body) {
    const std::string name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "application";
    try {
        if (!args.parse(argc, argv)) return 0;
        body(args);
        return 0;
    } catch (const Error& e) {
        std::cerr << "\n--> " << name << " error:\n    " << e.what() << "\n" << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "\n--> " << name << " internal error:\n    " << e.what() << "\n" << std::endl;
    }
    return 1;
}

}  // namespace sph
