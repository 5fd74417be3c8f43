#include "physics/EquationOfState.hpp"

#include "dictionary/Dictionary.hpp"

namespace sph {

EquationOfState EquationOfState::fromProperties(const Dictionary& properties) {
    EquationOfState eos;
    eos.rho0 = properties.scalar("rho0");
    eos.c0 = properties.scalar("c0");
    const Dictionary d = properties.subDict("equationOfState");
    const std::string type = d.word("type");
    eos.type = type == "linear" ? Type::linear : type == "idealGas" ? Type::idealGas : Type::tait;
    if (eos.type != Type::linear) eos.gamma = d.scalar("gamma");
    eos.backgroundPressure = d.scalar("backgroundPressure");
    return eos;
}

}  // namespace sph
