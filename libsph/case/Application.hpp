#pragma once
// Description
//     The common frame of every application: parse the arguments, run, and turn any Error
//     into a message on stderr and a non-zero exit status.

#include "case/ArgList.hpp"

#include <functional>

namespace sph {

//- Run body(args) after parsing argv; returns the process exit status
int runApplication(ArgList& args, int argc, char** argv, const std::function<void(const ArgList&)>& body);

}  // namespace sph
