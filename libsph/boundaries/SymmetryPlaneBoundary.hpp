#pragma once
// Description
//     A symmetry plane (sphGenerateDict symmetryPlane: the case holds one half): the mirror
//     images across it of the particles within a kernel support of it (the fluid's and each
//     solid set's), rebuilt every step. The fluid sees them as solid neighbours, so the
//     plane acts as a free-slip mirror; a fluid particle that drifts across the plane is
//     reflected back (its image crossing the other way). Images carry the mirrored
//     velocity, viscous velocity and (solids) normal; their density and pressure are
//     refreshed from their sources before each use.

#include "core/Error.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/ParticleViews.hpp"

#include <vector>

namespace sph {

template <int D>
class SymmetryPlaneBoundary {
public:
    //- The mirror image of one set
    struct Mirror {
        long source;  // -1: the fluid, else the solid set's index among the solids
        std::vector<std::size_t> of;  // source particle of each image
        std::vector<Real> x, v, rho, p, m, viscous, normal;  // normal: a solid's image only
        CellList<D> cells;
        //- The image as fluid neighbours (the fluid's image: source -1)
        FluidNeighbours<D> fluid() const {
            return {&cells.start(), FluidArrays<D>{x.data(), v.data(), rho.data(), p.data(), m.data(), of.size()}};
        }
    };
    //- The sets a plane mirrors: the fluid, each solid with the velocity its viscous terms
    //  see and whether its surface only slides (its images then at rest for continuity)
    struct Sources {
        const ParticleSet* fluid;
        std::vector<const ParticleSet*> solids;
        const std::vector<std::vector<Real>>* viscous;
        std::vector<bool> slides;
    };
    enum class Of { fluid, solids, all };

    SymmetryPlaneBoundary() = default;
    //- The plane x[axis] = position; images of the particles closer than reach
    SymmetryPlaneBoundary(int axis, Real position, Real reach) : axis_(axis), position_(position), reach_(reach) {}

    bool on() const { return axis_ >= 0; }
    int axis() const { return axis_; }
    Real position() const { return position_; }

    //- A position that crossed the plane reflected back (v too, where given); whether it was
    bool reflect(Real* x, Real* v = nullptr) const {
        if (axis_ < 0 || x[axis_] >= position_) return false;
        x[axis_] = 2 * position_ - x[axis_];
        if (v) v[axis_] = -v[axis_];
        return true;
    }

    //- The images of the sources now (in the grid's cells), with their state
    void build(const CellGrid<D>& grid, const Sources& s) {
        mirrors_.clear();
        if (axis_ < 0) return;
        add(grid, -1, *s.fluid, nullptr, false);
        for (std::size_t k = 0; k < s.solids.size(); ++k)
            add(grid, static_cast<long>(k), *s.solids[k], (*s.viscous)[k].data(), s.slides[k]);
        if (s.solids.size() + mirrors_.size() > 8) fail("more than 8 wall, body and mirror sets");
        refresh(s);
    }
    //- Copy the sources' current density, pressure (and solids' viscous velocity) into their images
    void refresh(const Sources& s, Of which = Of::all) {
        for (Mirror& m : mirrors_) {
            if ((which == Of::fluid && m.source >= 0) || (which == Of::solids && m.source < 0)) continue;
            const ParticleSet& set = m.source < 0 ? *s.fluid : *s.solids[m.source];
            const Real *rho = set.data(fields::density), *p = set.data(fields::pressure);
            const Real* viscous = m.source < 0 ? nullptr : (*s.viscous)[m.source].data();
            for (std::size_t k = 0; k < m.of.size(); ++k) {
                m.rho[k] = rho[m.of[k]];
                m.p[k] = p[m.of[k]];
                if (viscous)
                    for (int d = 0; d < D; ++d) m.viscous[k * D + d] = (d == axis_ ? -1 : 1) * viscous[m.of[k] * D + d];
            }
        }
    }

    const std::vector<Mirror>& mirrors() const { return mirrors_; }
    //- The fluid's image, or nullptr
    const Mirror* fluidImage() const {
        for (const Mirror& m : mirrors_)
            if (m.source < 0) return &m;
        return nullptr;
    }

private:
    void add(const CellGrid<D>& grid, long source, const ParticleSet& set, const Real* viscous, bool slides) {
        const int a = axis_;
        Mirror m;
        m.source = source;
        const Real* x = set.data(fields::position);
        for (std::size_t i = 0; i < set.size(); ++i)
            if (x[i * D + a] - position_ < reach_) m.of.push_back(i);
        const std::size_t n = m.of.size();
        std::vector<Real> images(n * D);
        for (std::size_t k = 0; k < n; ++k)
            for (int d = 0; d < D; ++d)
                images[k * D + d] = d == a ? 2 * position_ - x[m.of[k] * D + d] : x[m.of[k] * D + d];
        if (m.cells.build(grid, images.data(), n) >= 0)
            fail("the mirror images across the symmetry plane leave the domain: enlarge domain in system/controlDict");
        std::vector<std::size_t> sorted(n);
        for (std::size_t k = 0; k < n; ++k) sorted[k] = m.of[m.cells.order()[k]];
        m.of.swap(sorted);
        m.x.resize(n * D), m.v.resize(n * D), m.viscous.resize(n * D), m.normal.resize(source < 0 ? 0 : n * D);
        const Real* normal = source < 0 ? nullptr : set.data(fields::normal);
        m.rho.resize(n), m.p.resize(n), m.m.resize(n);
        const Real *v = set.data(fields::velocity), *mass = set.data(fields::mass);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = m.of[k];
            for (int d = 0; d < D; ++d) {
                const Real sign = d == a ? -1 : 1;
                m.x[k * D + d] = d == a ? 2 * position_ - x[i * D + d] : x[i * D + d];
                m.v[k * D + d] = slides ? 0 : sign * v[i * D + d];
                m.viscous[k * D + d] = sign * (viscous ? viscous[i * D + d] : v[i * D + d]);
                if (normal) m.normal[k * D + d] = sign * normal[i * D + d];
            }
            m.m[k] = mass[i];
        }
        mirrors_.push_back(std::move(m));
    }

    int axis_ = -1;
    Real position_ = 0, reach_ = 0;
    std::vector<Mirror> mirrors_;
};

}  // namespace sph
