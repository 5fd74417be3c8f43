#include "physics/EquationOfState.hpp"

#include "dictionary/Dictionary.hpp"

namespace sph {

EquationOfState EquationOfState::fromProperties(const Dictionary& properties) {
    EquationOfState eos;
    eos.rho0 = properties.scalar("rho0");
    eos.c0 = properties.scalar("c0");
    const Dictionary d = properties.subDict("equationOfState");
    eos.type = d.word("type") == "linear" ? Type::linear : Type::tait;
    if (eos.type == Type::tait) eos.gamma = d.scalar("gamma");
    eos.backgroundPressure = d.scalar("backgroundPressure");
    return eos;
}

}  // namespace sph
