// Description
//     The generalised wall boundary of Adami, Hu & Adams 2012 (sphSchemes wallBoundary:
//     adami): before each acceleration pass every wall and body particle takes the pressure
//     extrapolated from the fluid around it (and its mirror image), boundaries/AdamiWall.hpp.

#include "boundaries/AdamiWall.hpp"
#include "boundaries/WallBoundary.hpp"
#include "kernels/Kernels.hpp"

#include <functional>

namespace sph {

namespace {

template <int D>
class AdamiWallBoundary : public WallBoundary<D> {
public:
    explicit AdamiWallBoundary(const std::string& kernel) {
        withKernel(kernel, [&](auto k) {
            using K = decltype(k);
            extrapolate_ = [](const WallFluid<D>& f, const std::vector<long>& cells, const SolidArrays<D>& solid) {
                extrapolateWallPressure<D, K>(*f.grid, *f.start, f.fluid, cells, solid, f.gravity, f.h, *f.eos,
                                              f.image());
            };
        });
    }
    bool fromFluid() const override { return true; }
    void beforeAcceleration(const WallFluid<D>& f, const std::vector<long>& cells,
                            const SolidArrays<D>& solid) const override {
        extrapolate_(f, cells, solid);
    }

private:
    std::function<void(const WallFluid<D>&, const std::vector<long>&, const SolidArrays<D>&)> extrapolate_;
};

const AddWallBoundary<AdamiWallBoundary> added("adami");

}  // namespace

}  // namespace sph
