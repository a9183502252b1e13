// Love-Weber stress and the strong network against statics worked out here: two spheres in
// contact, a simple cubic stack resting on a plate under gravity, and a hand-built star of forces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/network/contact_list.hpp"
#include "analysis/network/love_weber_stress.hpp"
#include "analysis/network/strong_network.hpp"
#include "tests/network_packings.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

}  // namespace

TEST(NetworkStress, TwoSpheresGiveTheExactLoveStress) {
  const double r_a = 0.004, r_b = 0.006, overlap = 1e-4;
  const Vec3 n = Vec3(1, 2, 2) / 3.0;  // from a to b
  const Vec3 x_a(0.01, 0.02, 0.03), x_b = x_a + (r_a + r_b - overlap) * n;
  Frame f;
  add_sphere(f, x_a, r_a);
  add_sphere(f, x_b, r_b);
  const double fn = 2.5;                  // N, repulsive
  const Vec3 ft = 0.7 * Vec3(2, -1, 0) / std::sqrt(5.0);  // N, on a, perpendicular to n
  FrameContact c;
  c.a = f.id[0];
  c.b = f.id[1];
  c.normal_force = -fn * n;
  c.tangential_force = ft;
  f.contacts.push_back(c);

  // A box around both: sigma = (1/V) f (x) l, f the force on b, l = x_b - x_a.
  const double lo = -0.02, hi = 0.06, volume = std::pow(hi - lo, 3);
  const NetworkContactList list = build_contact_list(f, NetworkRegion::box({lo, hi, lo, hi, lo, hi}));
  const RegionStress s = region_stress(list, NetworkRegion::box({lo, hi, lo, hi, lo, hi}).volume());
  ASSERT_TRUE(s.stress);
  const Vec3 on_b = fn * n - ft, branch = x_b - x_a;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      EXPECT_NEAR((*s.stress)(r, col), on_b[r] * branch[col] / volume, 1e-12) << r << "," << col;
    }
  }
  EXPECT_GT(s.stress->trace(), 0.0);  // compression positive
  EXPECT_EQ(s.wall_moment, Mat3::Zero());

  // Each sphere: -(1/V_i) F_i (x) (x_c - x_i), the contact point where the overlap is halved.
  const Vec3 contact_point = x_a + (r_a - 0.5 * overlap) * n;
  const std::vector<Mat3> per = particle_stresses(list);
  ASSERT_EQ(per.size(), 2u);
  const Vec3 on_a = -on_b;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      EXPECT_NEAR(per[0](r, col), -on_a[r] * (contact_point - x_a)[col] / sphere_volume(r_a), 1e-6);
      EXPECT_NEAR(per[1](r, col), -on_b[r] * (contact_point - x_b)[col] / sphere_volume(r_b), 1e-6);
    }
  }
  // Their moments add up to the pair's.
  const Mat3 sum = per[0] * sphere_volume(r_a) + per[1] * sphere_volume(r_b);
  EXPECT_LT((sum - s.moment()).norm(), 1e-14);

  // A box around a alone: only a's part of the branch, up to the contact point.
  const NetworkContactList only_a = build_contact_list(f, NetworkRegion::box({0.008, 0.012, 0.018, 0.022, 0.028, 0.032}));
  ASSERT_EQ(only_a.region_particles, 1u);
  const Mat3 part = region_stress(only_a, std::nullopt).moment();
  EXPECT_LT((part - on_b * (contact_point - x_a).transpose()).norm(), 1e-14);
}

TEST(NetworkStress, CubicStackOnAPlateCarriesTheWeightAboveEachLayer) {
  const int nx = 3, ny = 2, nz = 5;
  const double d = 0.01, density = 2500, g = 9.81;
  const double weight = density * sphere_volume(0.5 * d) * g;
  Frame f = simple_cubic_block(nx, ny, nz, d);
  // Statics: a vertical contact carries the weight of the spheres above its lower sphere; the
  // horizontal ones carry nothing; the plate (z = -d/2) carries each column.
  touching_contacts(f, [&](std::size_t a, std::size_t b) {
    const int ka = int(a) / (nx * ny), kb = int(b) / (nx * ny);
    return ka == kb ? 0.0 : (nz - 1 - std::min(ka, kb)) * weight;
  });
  for (std::size_t i = 0; i < std::size_t(nx * ny); ++i) {
    FrameContact plate;
    plate.a = f.id[i];
    plate.b = 0;
    plate.with_wall = true;
    plate.normal_force = Vec3(0, 0, nz * weight);
    plate.point = f.position[i] - Vec3(0, 0, 0.5 * d);
    f.contacts.push_back(plate);
  }
  const double area = nx * d * ny * d;
  for (int k = 0; k < nz; ++k) {
    // A slab holding layer k: sigma_zz = the weight above its mid-plane over the footprint.
    const NetworkRegion slab = NetworkRegion::box({-0.5 * d, (nx - 0.5) * d, -0.5 * d, (ny - 0.5) * d, (k - 0.5) * d,
                                                   (k + 0.49) * d});
    const NetworkContactList list = build_contact_list(f, slab);
    ASSERT_EQ(list.region_particles, std::size_t(nx * ny));
    const RegionStress s = region_stress(list, area * d);
    const double above = nx * ny * (nz - k - 0.5) * weight;
    EXPECT_NEAR((*s.stress)(2, 2), above / area, 1e-9 * above / area) << "layer " << k;
    EXPECT_NEAR((*s.stress)(0, 0), 0.0, 1e-12);
    EXPECT_NEAR((*s.stress)(1, 1), 0.0, 1e-12);
    EXPECT_NEAR((*s.stress)(0, 2), 0.0, 1e-12);
    if (k == 0) EXPECT_GT(s.wall_moment(2, 2), 0.0);  // the plate's forces are boundary forces
    else EXPECT_EQ(s.wall_moment, Mat3::Zero());
  }
  // Per sphere: sigma_zz V_i = (force above + force below) d/2 = the weight above its centre times d.
  const NetworkContactList all = build_contact_list(f, NetworkRegion::all());
  const std::vector<Mat3> per = particle_stresses(all);
  for (std::size_t i = 0; i < all.region_particles; ++i) {
    const int k = int(std::lround(all.particles[i].position.z() / d));
    EXPECT_NEAR(per[i](2, 2) * sphere_volume(0.5 * d), (nz - k - 0.5) * weight * d, 1e-12) << "sphere " << i;
  }
}

TEST(NetworkStress, StrongNetworkSharesOfAHandBuiltStar) {
  // A centre sphere touched from above (3 N), from both sides along x (1 N each) and along y
  // (0.5 N). <f> = 5.5 / 4, so only the vertical contact is strong.
  const double d = 0.01;
  Frame f;
  add_sphere(f, Vec3::Zero(), 0.5 * d);
  add_sphere(f, Vec3(0, 0, d), 0.5 * d);
  add_sphere(f, Vec3(d, 0, 0), 0.5 * d);
  add_sphere(f, Vec3(-d, 0, 0), 0.5 * d);
  add_sphere(f, Vec3(0, d, 0), 0.5 * d);
  f.contacts.push_back(pair_contact(f, 0, 1, 3.0));
  f.contacts.push_back(pair_contact(f, 0, 2, 1.0));
  f.contacts.push_back(pair_contact(f, 0, 3, 1.0));
  f.contacts.push_back(pair_contact(f, 0, 4, 0.5));
  const StrongNetwork s = strong_network(build_contact_list(f, NetworkRegion::all()));
  EXPECT_DOUBLE_EQ(s.mean_normal_force, 5.5 / 4);
  EXPECT_EQ(s.strong_contacts, 1u);
  EXPECT_DOUBLE_EQ(s.contact_share, 0.25);
  EXPECT_DOUBLE_EQ(s.normal_force_share, 3.0 / 5.5);
  // sigma V / d = diag(2, 0.5, 3), the strong part diag(0, 0, 3): traces 5.5 and 3.
  EXPECT_NEAR(s.mean_stress_share, 3.0 / 5.5, 1e-14);
  // Deviators: diag(2, 0.5, 3) - 11/6 and diag(0, 0, 3) - 1 = diag(-1, -1, 2).
  const double m = 5.5 / 3;
  const double whole[3] = {2 - m, 0.5 - m, 3 - m}, strong[3] = {-1, -1, 2};
  double strong_on_whole = 0, whole_on_whole = 0;
  for (int k = 0; k < 3; ++k) {
    strong_on_whole += strong[k] * whole[k];
    whole_on_whole += whole[k] * whole[k];
  }
  EXPECT_NEAR(s.deviatoric_stress_share, strong_on_whole / whole_on_whole, 1e-13);
  EXPECT_GT(s.deviatoric_stress_share, 1.0);  // the weak contacts push against the deviator here
}

TEST(NetworkStress, MeanAndDeviatoricStressOfAnAxialState) {
  // sigma = diag(p - q/3, p - q/3, p + 2q/3): mean p, von Mises q.
  const double p = 7.0, q = 3.0;
  Mat3 sigma = Mat3::Zero();
  sigma.diagonal() << p - q / 3, p - q / 3, p + 2 * q / 3;
  EXPECT_NEAR(mean_stress(sigma), p, 1e-14);
  EXPECT_NEAR(deviatoric_stress(sigma), q, 1e-14);
}
