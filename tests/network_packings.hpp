#pragma once
// Hand-built packings for the network tests: frames of spheres on a lattice whose contacts are
// listed by geometry (every pair closer than a diameter plus a tolerance), with forces set by
// the test from statics it works out itself.
#include <cstdint>
#include <functional>
#include <vector>

#include "analysis/frame.hpp"

namespace sandpile::testing {

inline void add_sphere(Frame& f, const Vec3& x, double radius) {
  f.id.push_back(std::int64_t(f.id.size()) + 1);
  f.position.push_back(x);
  f.velocity.push_back(Vec3::Zero());
  f.angular_velocity.push_back(Vec3::Zero());
  f.radius.push_back(radius);
}

// A pair contact between rows a and b with the given normal force magnitude on a (pointing from
// b to a, repulsive) and tangential force on a.
inline FrameContact pair_contact(const Frame& f, std::size_t a, std::size_t b, double normal_force,
                                 const Vec3& tangential_force = Vec3::Zero()) {
  FrameContact c;
  c.a = f.id[a];
  c.b = f.id[b];
  const Vec3 n = (f.position[b] - f.position[a]).normalized();
  c.normal_force = -normal_force * n;
  c.tangential_force = tangential_force;
  c.point = f.position[a] + f.radius[a] * n;
  return c;
}

// A contact of row a with wall `wall` at `point`, with these normal and tangential forces on a.
inline FrameContact wall_contact(const Frame& f, std::size_t a, const Vec3& point, const Vec3& normal_force,
                                 const Vec3& tangential_force = Vec3::Zero(), std::int64_t wall = 0) {
  FrameContact c;
  c.a = f.id[a];
  c.b = wall;
  c.with_wall = true;
  c.point = point;
  c.normal_force = normal_force;
  c.tangential_force = tangential_force;
  return c;
}

// Every pair of rows whose centres are within a diameter (1e-9 relative) becomes a contact,
// with the force `force(a, b)` (N, repulsive) on a; a < b.
inline void touching_contacts(Frame& f, const std::function<double(std::size_t, std::size_t)>& force) {
  for (std::size_t a = 0; a < f.size(); ++a) {
    for (std::size_t b = a + 1; b < f.size(); ++b) {
      const double reach = f.radius[a] + f.radius[b];
      if ((f.position[b] - f.position[a]).norm() <= reach * (1.0 + 1e-9)) {
        f.contacts.push_back(pair_contact(f, a, b, force(a, b)));
      }
    }
  }
}

// nx * ny * nz spheres of diameter d on a simple cubic lattice, the first at the origin; row
// (i, j, k) is i + nx (j + ny k).
inline Frame simple_cubic_block(int nx, int ny, int nz, double d) {
  Frame f;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) add_sphere(f, d * Vec3(i, j, k), 0.5 * d);
  return f;
}

// An FCC block of n^3 cubic cells of side a (4 sites per cell, sites on the far faces left
// out), spheres of diameter a / sqrt(2) so nearest neighbours touch.
inline Frame fcc_block(int n, double a) {
  Frame f;
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const Vec3& b : basis) add_sphere(f, a * (Vec3(i, j, k) + b), 0.5 * a / std::sqrt(2.0));
  return f;
}

}  // namespace sandpile::testing
