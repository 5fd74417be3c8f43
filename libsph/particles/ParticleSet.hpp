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
//     The solver looks its fields up by the names of particles/FieldNames.hpp, once per pass
//     (data, vectors), the shape checked there. Set attributes (numbers constant over the set,
//     e.g. a body's referencePoint) are those of particles/SetAttributes.hpp, their lengths
//     checked where they are set.

#include "core/Types.hpp"
#include "particles/FieldNames.hpp"
#include "particles/SetAttributes.hpp"

#include <map>
#include <type_traits>
#include <string>
#include <vector>

namespace sph {

enum class SetKind { fluid, wall, body };
std::string kindName(SetKind kind);
SetKind kindFromName(const std::string& name);

//- A vector field's values as points of dimension D: view[i] is particle i's vector
template <int D, class R = Real>
struct VectorView {
    R* values = nullptr;
    std::size_t size = 0;
    auto operator[](std::size_t i) const {
        using V = std::conditional_t<std::is_const_v<R>, const Vec<D>, Vec<D>>;
        return Eigen::Map<V>(values + i * D);
    }
};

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

    //- A field the solver knows, its shape checked (FieldNames.hpp)
    Field& field(const FieldName& f) { return checked(f); }
    const Field& field(const FieldName& f) const { return checked(f); }
    Real* data(const FieldName& f) { return checked(f).values.data(); }
    const Real* data(const FieldName& f) const { return checked(f).values.data(); }
    bool hasField(const FieldName& f) const { return hasField(std::string(f.name)); }
    //- Register a field the solver knows with its unit and shape
    Field& addField(const FieldName& f) { return addField(f.name, f.unit, f.vector ? dimension_ : 1); }
    //- A vector field as points of dimension D, looked up once: view[i] is particle i's
    template <int D>
    VectorView<D> vectors(const FieldName& f) {
        return {dimensionChecked<D>(f).values.data(), size_};
    }
    template <int D>
    VectorView<D, const Real> vectors(const FieldName& f) const {
        return {dimensionChecked<D>(f).values.data(), size_};
    }

    //- The set's attributes by name, as written to its particle file
    const std::map<std::string, std::vector<Real>>& attributes() const { return attributes_; }
    bool has(const AttributeName& a) const { return attributes_.count(a.name) != 0; }
    //- An attribute's numbers; an error naming the set where it has none
    const std::vector<Real>& attribute(const AttributeName& a) const;
    std::vector<Real>& attribute(const AttributeName& a);
    //- A point or vector attribute (length dimension)
    template <int D>
    Vec<D> vectorAttribute(const AttributeName& a) const {
        return Eigen::Map<const Vec<D>>(attribute(a).data());
    }
    //- Set an attribute; its length is checked against SetAttributes.hpp
    void setAttribute(const AttributeName& a, std::vector<Real> values);
    //- Set the attribute of that name; an unknown name or a wrong length is an error naming where
    //  (the particle file read)
    void setAttribute(const std::string& name, std::vector<Real> values, const std::string& where);

    //- Bytes held by the fields
    std::size_t bytes() const;

private:
    const Field& checked(const FieldName& f) const;
    Field& checked(const FieldName& f) { return const_cast<Field&>(static_cast<const ParticleSet&>(*this).checked(f)); }
    template <int D>
    const Field& dimensionChecked(const FieldName& f) const;
    template <int D>
    Field& dimensionChecked(const FieldName& f) {
        return const_cast<Field&>(static_cast<const ParticleSet&>(*this).dimensionChecked<D>(f));
    }

    std::string name_;
    SetKind kind_;
    int dimension_;
    std::size_t size_ = 0;
    std::vector<Field> fields_;
    std::map<std::string, std::vector<Real>> attributes_;
    //- reorder's buffers, one per component count: a field swaps its values with the buffer
    //  of its own size, so that no step allocates (one shared buffer was regrown, and its
    //  fresh pages zeroed, at every change from scalar to vector fields)
    std::vector<std::vector<Real>> scratch_;
};

}  // namespace sph
