#pragma once
// A regular grid of points with one spacing along every axis, x varying fastest (the order of VTK
// image data and of the CSV rows).
#include <array>
#include <cstddef>

#include "sim/physics/vector.hpp"

namespace sandpile {

struct FieldGrid {
  Vec3 origin = Vec3::Zero();  // the first point (m)
  double spacing = 0.0;        // m
  std::array<int, 3> points{};  // along x, y, z

  std::size_t size() const { return std::size_t(points[0]) * std::size_t(points[1]) * std::size_t(points[2]); }
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(points[1]) + std::size_t(j)) * std::size_t(points[0]) + std::size_t(i);
  }
  Vec3 point(int i, int j, int k) const { return origin + spacing * Vec3(i, j, k); }

  // Points from lo at every spacing up to the first at or beyond hi, along each axis. Throws
  // std::invalid_argument for a non-positive spacing, bounds that are not finite or not ordered,
  // or more than max_points points (a spacing far too fine for the box; the fields take about 700
  // bytes a point, so the default cap is a few GB).
  static FieldGrid covering(const Vec3& lo, const Vec3& hi, double spacing, std::size_t max_points = 5'000'000);
};

}  // namespace sandpile
