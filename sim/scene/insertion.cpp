#include "sim/scene/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

std::int64_t InsertionSpec::first_event_covering(double due) const {
  // The smallest e with due <= start + e every, the runtime's own comparison, from a guess at it.
  const double guess = std::ceil((due - start) / every);
  if (!(guess < 9.0e18)) return std::numeric_limits<std::int64_t>::max();
  std::int64_t e = std::max<std::int64_t>(0, std::int64_t(guess));
  while (e > 0 && due <= event_time(e - 1)) --e;
  while (due > event_time(e)) ++e;
  return e;
}

std::mt19937_64 insertion_event_engine(std::uint64_t seed, std::int64_t event) {
  const std::uint64_t e = std::uint64_t(event);
  std::seed_seq sequence{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(0x696E73),
                         std::uint32_t(e), std::uint32_t(e >> 32)};
  return std::mt19937_64(sequence);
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
  const std::size_t expected = std::size_t(std::min(most_spheres(spec, density), double(kMaxInsertedSpheres)));
  plan.diameters.reserve(expected);
  plan.due.reserve(expected);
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
  // Spheres of one event are a run of the plan (due times do not decrease).
  BatchLoad load;
  double largest_volume = 0.0, volume = 0.0;
  std::size_t batch = 0, first = 0;
  std::int64_t event = -1;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const std::int64_t e = spec.first_event_covering(plan.due[k]);
    if (e != event) event = e, volume = 0.0, batch = 0, first = k;
    volume += std::numbers::pi * std::pow(plan.diameters[k], 3) / 6.0;
    ++batch;
    if (batch > load.largest_batch) load.largest_batch = batch, load.first = first, load.event = e;
    largest_volume = std::max(largest_volume, volume);
  }
  load.solid_fraction = largest_volume / spec.region.volume();
  return load;
}

std::size_t placed_in_empty_region(const InsertionSpec& spec, const InsertionPlan& plan, const BatchLoad& load,
                                   std::uint64_t seed) {
  if (load.largest_batch == 0) return 0;
  const auto begin = plan.diameters.begin() + std::ptrdiff_t(load.first);
  OccupancyGrid grid(*std::max_element(begin, begin + std::ptrdiff_t(load.largest_batch)));
  std::mt19937_64 engine = insertion_event_engine(seed, load.event);
  std::size_t placed = 0;
  for (std::size_t k = load.first; k < load.first + load.largest_batch; ++k) {
    const double r = 0.5 * plan.diameters[k];
    const auto x = draw_clear_centre(spec.region, grid, r, engine, [](const Vec3&) { return true; });
    if (!x) break;
    grid.add(*x, r);
    ++placed;
  }
  return placed;
}

}  // namespace sandpile
