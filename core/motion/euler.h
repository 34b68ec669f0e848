#pragma once
// Conversions between rotations and BVH Euler channels (intrinsic, in the listed order).

#include <array>
#include <optional>

#include "core/motion/math_types.h"

namespace ks {

/// Rotation about one axis (0 = x, 1 = y, 2 = z) by `degrees`.
Quat axis_rotation(int axis, double degrees);

/// Intrinsic composition R = R_a0(d0) * R_a1(d1) * R_a2(d2), angles in degrees.
Quat euler_to_quat(const std::array<int, 3>& axes, const std::array<double, 3>& degrees);

/// Angles (degrees) with R = R_a0 * R_a1 * R_a2 for three distinct axes. Without `near` the
/// principal solution is returned (middle angle in [-90, 90], others in (-180, 180]); with it,
/// the equivalent solution closest to `near`, so that consecutive frames stay continuous.
std::array<double, 3> quat_to_euler(const Quat& q, const std::array<int, 3>& axes,
                                    const std::optional<std::array<double, 3>>& near = {});

}  // namespace ks
