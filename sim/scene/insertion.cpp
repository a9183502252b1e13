#include "sim/scene/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "sim/scene/unit_uniform.hpp"

namespace sandpile {
namespace {

// Two unit vectors across a cylinder's axis.
std::pair<Vec3, Vec3> across(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 a = axis.cross(helper).normalized();
  return {a, axis.cross(a)};
}

double sphere_mass(double d, double density) { return density * std::numbers::pi * d * d * d / 6.0; }

}  // namespace

double InsertionRegion::volume() const {
  if (shape == Shape::box) return (max - min).prod();
  return std::numbers::pi * radius * radius * height;
}

bool InsertionRegion::holds_sphere(double r) const {
  if (shape == Shape::box) return ((max - min).array() >= 2.0 * r).all();
  return radius >= r && height >= 2.0 * r;
}

std::optional<Vec3> InsertionRegion::centre(double r, double u1, double u2, double u3) const {
  if (shape == Shape::box) {
    const Vec3 lo = min.array() + r, span = (max - min).array() - 2.0 * r;
    return Vec3(lo.x() + u1 * span.x(), lo.y() + u2 * span.y(), lo.z() + u3 * span.z());
  }
  // A point of the square round the disc of reach radius - r, kept if inside it: uniform over the disc.
  const double reach = radius - r;
  const double a = (2.0 * u1 - 1.0) * reach, b = (2.0 * u2 - 1.0) * reach;
  if (a * a + b * b > reach * reach) return std::nullopt;
  const auto [e1, e2] = across(axis);
  return Vec3(base_centre + a * e1 + b * e2 + (r + u3 * (height - 2.0 * r)) * axis);
}

double InsertionRegion::extent_along(const Vec3& direction) const {
  if (shape == Shape::box) return (max - min).cwiseAbs().dot(direction.cwiseAbs());
  // A cylinder's length along its axis plus its diameter across it, projected.
  const double along = std::abs(axis.dot(direction));
  return height * along + 2.0 * radius * std::sqrt(std::max(0.0, 1.0 - along * along));
}

Vec3 InsertionRegion::lower_corner() const {
  if (shape == Shape::box) return min;
  // Each end disc reaches radius sqrt(1 - a_i^2) along axis i.
  const Vec3 reach = radius * (Vec3::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return base_centre.cwiseMin(base_centre + height * axis) - reach;
}

Vec3 InsertionRegion::upper_corner() const {
  if (shape == Shape::box) return max;
  const Vec3 reach = radius * (Vec3::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return base_centre.cwiseMax(base_centre + height * axis) + reach;
}

std::size_t InsertionPlan::due_by(double time) const {
  return std::size_t(std::upper_bound(due.begin(), due.end(), time) - due.begin());
}

double most_spheres(const InsertionSpec& spec, double density) {
  if (spec.count) return double(*spec.count);
  const double smallest = spec.size_distribution ? truncation(*spec.size_distribution).min : spec.diameter;
  const double per_second = spec.number_rate ? *spec.number_rate : *spec.mass_rate / sphere_mass(smallest, density);
  return std::ceil(per_second * (*spec.until - spec.start));
}

InsertionPlan plan_insertion(const InsertionSpec& spec, double density, std::uint64_t seed) {
  // A stream of its own ("ins" as a tag), so that adding an insertion leaves the fill's draws alone.
  std::seed_seq sequence{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(0x696E73)};
  std::mt19937_64 engine(sequence);
  std::optional<NumberSizeLaw> law;
  if (spec.size_distribution) law.emplace(*spec.size_distribution);
  InsertionPlan plan;
  double mass_before = 0.0;
  for (std::uint64_t k = 0; k < kMaxInsertedSpheres; ++k) {
    // Sphere k falls due once the stream has delivered what comes before it: k spheres at the
    // number rate, or the mass of spheres 0 .. k-1 at the mass rate.
    const double due = spec.start + (spec.number_rate ? double(k) / *spec.number_rate : mass_before / *spec.mass_rate);
    if (spec.count ? k >= *spec.count : !(due < *spec.until)) break;
    const double d = law ? law->quantile(unit_uniform(engine)) : spec.diameter;
    plan.diameters.push_back(d);
    plan.due.push_back(due);
    mass_before += sphere_mass(d, density);
  }
  plan.total_mass = mass_before;
  return plan;
}

BatchLoad largest_batch(const InsertionSpec& spec, const InsertionPlan& plan) {
  // Event e = 0, 1, ... at start + e every places the spheres due in the interval it closes:
  // sphere k first at event ceil((due_k - start) / every). Spheres of one event are a run of the plan.
  BatchLoad load;
  double largest_volume = 0.0, volume = 0.0;
  std::size_t batch = 0;
  double event = -1.0;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const double e = std::ceil((plan.due[k] - spec.start) / spec.every);
    if (e != event) event = e, volume = 0.0, batch = 0;
    volume += std::numbers::pi * std::pow(plan.diameters[k], 3) / 6.0;
    ++batch;
    load.largest_batch = std::max(load.largest_batch, batch);
    largest_volume = std::max(largest_volume, volume);
  }
  load.solid_fraction = largest_volume / spec.region.volume();
  return load;
}

}  // namespace sandpile
