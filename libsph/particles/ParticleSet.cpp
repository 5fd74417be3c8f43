#include "particles/ParticleSet.hpp"

#include <algorithm>

#include "core/Error.hpp"

namespace sph {

std::string kindName(SetKind kind) {
    switch (kind) {
        case SetKind::fluid:
            return "fluid";
        case SetKind::wall:
            return "wall";
        case SetKind::body:
            return "body";
    }
    return "";
}

SetKind kindFromName(const std::string& name) {
    if (name == "fluid") return SetKind::fluid;
    if (name == "wall") return SetKind::wall;
    if (name == "body") return SetKind::body;
    fail("unknown particle set kind '" + name + "' (expected fluid, wall or body)");
}

ParticleSet::ParticleSet(std::string name, SetKind kind, int dimension)
    : name_(std::move(name)), kind_(kind), dimension_(dimension) {
    if (dimension < 1 || dimension > 3) fail("particle set '" + name_ + "': dimension must be 1, 2 or 3");
}

ParticleSet ParticleSet::withStandardFields(std::string name, SetKind kind, int dimension, std::size_t n) {
    ParticleSet set(std::move(name), kind, dimension);
    set.addField("position", "m", dimension);
    set.addField("velocity", "m/s", dimension);
    set.addField("density", "kg/m^3", 1);
    set.addField("pressure", "Pa", 1);
    set.addField("mass", "kg", 1);
    if (kind != SetKind::fluid) set.addField("normal", "1", dimension);
    set.resize(n);
    return set;
}

Field& ParticleSet::addField(const std::string& name, const std::string& unit, int components) {
    if (hasField(name)) fail("particle set '" + name_ + "': field '" + name + "' registered twice");
    if (components != 1 && components != dimension_)
        fail("particle set '" + name_ + "': field '" + name + "' must have 1 or " + std::to_string(dimension_) +
             " components");
    fields_.push_back({name, unit, components, std::vector<Real>(size_ * components, Real(0))});
    return fields_.back();
}

bool ParticleSet::hasField(const std::string& name) const {
    for (const auto& f : fields_)
        if (f.name == name) return true;
    return false;
}

Field& ParticleSet::field(const std::string& name) {
    return const_cast<Field&>(static_cast<const ParticleSet&>(*this).field(name));
}

const Field& ParticleSet::field(const std::string& name) const {
    for (const auto& f : fields_)
        if (f.name == name) return f;
    fail("particle set '" + name_ + "' has no field '" + name + "'");
}

const Field& ParticleSet::checked(const FieldName& f) const {
    const Field& field = this->field(f.name);
    if (field.components != (f.vector ? dimension_ : 1))
        fail("particle set '" + name_ + "': field '" + f.name + "' has " + std::to_string(field.components) +
             " components, expected " + std::to_string(f.vector ? dimension_ : 1));
    return field;
}

template <int D>
const Field& ParticleSet::dimensionChecked(const FieldName& f) const {
    if (!f.vector || D != dimension_)
        fail("particle set '" + name_ + "' (" + std::to_string(dimension_) + "D): field '" + f.name +
             "' asked for as " + std::to_string(D) + "D vectors");
    return checked(f);
}

template const Field& ParticleSet::dimensionChecked<1>(const FieldName&) const;
template const Field& ParticleSet::dimensionChecked<2>(const FieldName&) const;
template const Field& ParticleSet::dimensionChecked<3>(const FieldName&) const;

const std::vector<Real>& ParticleSet::attribute(const AttributeName& a) const {
    const auto it = attributes_.find(a.name);
    if (it == attributes_.end())
        fail("particle set '" + name_ + "' has no " + a.name + " attribute (" + a.meaning +
             "): regenerate the case with sphGenerate");
    return it->second;
}

std::vector<Real>& ParticleSet::attribute(const AttributeName& a) {
    return const_cast<std::vector<Real>&>(static_cast<const ParticleSet&>(*this).attribute(a));
}

void ParticleSet::setAttribute(const AttributeName& a, std::vector<Real> values) {
    if (!attributeLengthFits(a, dimension_, values.size()))
        fail("particle set '" + name_ + "': attribute " + a.name + " given " + std::to_string(values.size()) +
             " numbers, expected " + expectedAttributeLength(a, dimension_));
    attributes_[a.name] = std::move(values);
}

void ParticleSet::setAttribute(const std::string& name, std::vector<Real> values, const std::string& where) {
    const AttributeName* a = findAttribute(name);
    if (!a) {
        std::vector<std::string> names;
        for (const AttributeName& known : knownAttributes()) names.push_back(known.name);
        fail(where + ": unknown set attribute '" + name + "'; did you mean '" + closestMatch(name, names) +
             "'? (particle files are written by sphGenerate and sphSolve)");
    }
    if (!attributeLengthFits(*a, dimension_, values.size()))
        fail(where + ": attribute " + name + " has " + std::to_string(values.size()) + " numbers, expected " +
             expectedAttributeLength(*a, dimension_) + " in " + std::to_string(dimension_) + "D");
    attributes_[name] = std::move(values);
}

void ParticleSet::resize(std::size_t n) {
    size_ = n;
    for (auto& f : fields_) f.values.resize(n * f.components, Real(0));
}

void ParticleSet::reorder(const std::vector<Label>& order) {
    if (order.size() != size_) fail("particle set '" + name_ + "': reorder needs one index per particle");
    for (auto& f : fields_) {
        const int c = f.components;
        if (scratch_.size() <= static_cast<std::size_t>(c)) scratch_.resize(static_cast<std::size_t>(c) + 1);
        std::vector<Real>& scratch = scratch_[static_cast<std::size_t>(c)];
        scratch.resize(f.values.size());
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < size_; ++k)
            for (int d = 0; d < c; ++d) scratch[k * c + d] = f.values[order[k] * c + d];
        f.values.swap(scratch);
    }
}

void ParticleSet::keepOnly(const std::vector<char>& keep) {
    if (keep.size() != size_) fail("particle set '" + name_ + "': keepOnly needs one flag per particle");
    const std::size_t kept =
        static_cast<std::size_t>(std::count_if(keep.begin(), keep.end(), [](char k) { return k != 0; }));
    for (auto& f : fields_) {
        const int c = f.components;
        std::size_t k = 0;
        for (std::size_t i = 0; i < size_; ++i)
            if (keep[i]) {
                for (int d = 0; d < c; ++d) f.values[k * c + d] = f.values[i * c + d];
                ++k;
            }
        f.values.resize(kept * c);
    }
    size_ = kept;
}

std::size_t ParticleSet::bytes() const {
    std::size_t b = 0;
    for (const auto& f : fields_) b += f.values.size() * sizeof(Real);
    return b;
}

}  // namespace sph
