#pragma once
// The one vector type used inside the simulator: SI units everywhere.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace sandpile {
using Vec3 = Eigen::Vector3d;
}
