#pragma once
// How abruptly a motion changes speed, frame by frame: what a cut is judged by.

#include <span>
#include <vector>

#include "core/motion/math_types.h"

namespace ks {

/// Velocity change ("jump") of frame t of a motion: max over joints of
/// |p(t+1) − 2 p(t) + p(t−1)| · fps, in m/s (the change between the frame-to-frame velocities
/// before and after t). `positions` are frame-major, `joints` per frame; the result has one
/// value per frame, 0 for the first and last frame.
std::vector<double> velocity_changes(std::span<const Vec3> positions, int joints, double fps);

}  // namespace ks
