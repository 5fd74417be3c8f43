#pragma once
// Description
//     The turning of a rigid body in D dimensions. An axial vector (angular velocity,
//     angular acceleration, moment) is one number about z in 2D and a 3-vector in 3D; a
//     turn is a D x D rotation matrix. A particle at r from the point the body turns about
//     moves at V + omega x r and accelerates at A + alpha x r + omega x (omega x r)
//     (2D: omega x (omega x r) = -omega^2 r). A body's orientation since it was generated is
//     kept in its set's `orientation` attribute: the angle [rad, counterclockwise] in 2D,
//     the unit quaternion (w, x, y, z) in 3D (Eigen's convention: rotates as R(q) r).

#include "core/Types.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace sph {

template <int D>
using AxialVector = Eigen::Matrix<Real, D == 3 ? 3 : 1, 1>;

template <int D>
using Rotation = Eigen::Matrix<Real, D, D>;

//- omega x r (zero in 1D)
template <int D>
Vec<D> cross(const AxialVector<D>& omega, const Vec<D>& r) {
    if constexpr (D == 2)
        return Vec<D>(-omega[0] * r.y(), omega[0] * r.x());
    else if constexpr (D == 3)
        return omega.cross(r);
    else
        return Vec<D>::Zero();
}

//- r x F (zero in 1D)
template <int D>
AxialVector<D> moment(const Vec<D>& r, const Vec<D>& force) {
    if constexpr (D == 2)
        return AxialVector<D>(r.x() * force.y() - r.y() * force.x());
    else if constexpr (D == 3)
        return r.cross(force);
    else
        return AxialVector<D>::Zero();
}

//- The acceleration of a point at r from the turning point: alpha x r + omega x (omega x r)
template <int D>
Vec<D> turningAcceleration(const AxialVector<D>& omega, const AxialVector<D>& alpha, const Vec<D>& r) {
    return cross<D>(alpha, r) + cross<D>(omega, cross<D>(omega, r));
}

//- The 2D rotation by angle [rad, counterclockwise]
inline Rotation<2> planeRotation(Real angle) {
    const Real c = std::cos(angle), s = std::sin(angle);
    Rotation<2> R;
    R << c, -s, s, c;
    return R;
}

//- The orientation attribute of a body that has not turned
template <int D>
std::vector<Real> unturnedOrientation() {
    if constexpr (D == 3)
        return {1, 0, 0, 0};
    else
        return {0};
}

//- The rotation an orientation attribute holds
template <int D>
Rotation<D> rotationOf(const std::vector<Real>& orientation) {
    if constexpr (D == 2) {
        return planeRotation(orientation.at(0));
    } else if constexpr (D == 3) {
        return Eigen::Quaternion<Real>(orientation.at(0), orientation.at(1), orientation.at(2), orientation.at(3))
            .normalized()
            .toRotationMatrix();
    } else {
        (void)orientation;
        return Rotation<D>::Identity();
    }
}

//- The orientation after a further turn R
template <int D>
std::vector<Real> turnedOrientation(const std::vector<Real>& orientation, const Rotation<D>& R) {
    if constexpr (D == 2) {
        return {orientation.at(0) + std::atan2(R(1, 0), R(0, 0))};
    } else if constexpr (D == 3) {
        const Eigen::Quaternion<Real> q =
            (Eigen::Quaternion<Real>(R) *
             Eigen::Quaternion<Real>(orientation.at(0), orientation.at(1), orientation.at(2), orientation.at(3)))
                .normalized();
        return {q.w(), q.x(), q.y(), q.z()};
    } else {
        (void)R;
        return orientation;
    }
}

}  // namespace sph
