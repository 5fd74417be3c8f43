#pragma once
// Description
//     One set of particles (the fluid, the walls, or one rigid body) as a structure of arrays.
//     Fields are registered by name with their SI unit and number of components (1 for a
//     scalar, the spatial dimension for a vector), so that output, restart and reordering
//     iterate over the registry instead of listing fields by hand.
//
//     Standard fields (all SI): position [m], velocity [m/s], density [kg/m^3],
//     pressure [Pa], mass [kg]; walls and bodies add normal [-], the unit normal of the solid
//     surface pointing out of the solid into the fluid.
//     Set attributes (constant over the set, e.g. a body's referencePoint) are kept as named
//     lists of numbers.

#include "core/Types.hpp"

#include <map>
#include <string>
#include <vector>

namespace sph {

enum class SetKind { fluid, wall, body };
std::string kindName(SetKind kind);
SetKind kindFromName(const std::string& name);

struct Field {
    std::string name;
    std::string unit;
    int components;
    std::vector<Real> values;  // particle i, component c at values[i*components + c]
};

class ParticleSet {
public:
    ParticleSet(std::string name, SetKind kind, int dimension);

    //- A set with the standard fields of its kind, sized for n particles (zero-filled)
    static ParticleSet withStandardFields(std::string name, SetKind kind, int dimension, std::size_t n);

    const std::string& name() const { return name_; }
    SetKind kind() const { return kind_; }
    int dimension() const { return dimension_; }
    std::size_t size() const { return size_; }

    //- Register a field; components is 1 (scalar) or dimension() (vector)
    Field& addField(const std::string& name, const std::string& unit, int components);
    bool hasField(const std::string& name) const;
    Field& field(const std::string& name);
    const Field& field(const std::string& name) const;
    const std::vector<Field>& fields() const { return fields_; }
    std::vector<Field>& fields() { return fields_; }

    //- Resize every field to n particles (new entries zero)
    void resize(std::size_t n);
    //- Permute every field: particle k becomes the old particle order[k]
    void reorder(const std::vector<Label>& order);
    //- Keep the particles whose keep[i] is true, in their order (the others are removed)
    void keepOnly(const std::vector<char>& keep);
    //- Start of a field's values
    Real* data(const std::string& name) { return field(name).values.data(); }
    const Real* data(const std::string& name) const { return field(name).values.data(); }

    //- Typed view of a vector field's particle i
    template <int D>
    Eigen::Map<Vec<D>> vec(const std::string& name, std::size_t i) {
        return Eigen::Map<Vec<D>>(field(name).values.data() + i * D);
    }
    template <int D>
    Eigen::Map<const Vec<D>> vec(const std::string& name, std::size_t i) const {
        return Eigen::Map<const Vec<D>>(field(name).values.data() + i * D);
    }

    std::map<std::string, std::vector<Real>>& attributes() { return attributes_; }
    const std::map<std::string, std::vector<Real>>& attributes() const { return attributes_; }

    //- Bytes held by the fields
    std::size_t bytes() const;

private:
    std::string name_;
    SetKind kind_;
    int dimension_;
    std::size_t size_ = 0;
    std::vector<Field> fields_;
    std::map<std::string, std::vector<Real>> attributes_;
    std::vector<Real> scratch_;
};

}  // namespace sph
