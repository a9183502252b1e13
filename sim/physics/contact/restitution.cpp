#include "sim/physics/contact/restitution.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace sandpile::restitution {
namespace {

// With k = (4/3) E* sqrt(R*), the law m* x'' = -k x^(3/2) - c sqrt(6 m* E* sqrt(R* x)) x' reads,
// in x = L X and t = T s with (k/m*) T^2 sqrt(L) = 1 and v T = L (v the impact speed),
// X'' = -X^(3/2) - c sqrt(9/2) X^(1/4) X': nothing of v, m*, R* or E* is left.
constexpr double kDampingFactor = 2.1213203435596424;  // sqrt(9/2) = sqrt(6 * 3/4)
constexpr double kStep = 1e-4;                           // in units of T (a contact lasts about 3.2): e to 1e-7
constexpr double kLargestDamping = 8.0;                  // bisection bracket

double acceleration(double overlap, double speed, double damping) {
  const double x = std::max(overlap, 0.0);
  const double repulsive = x * std::sqrt(x) + damping * kDampingFactor * std::sqrt(std::sqrt(x)) * speed;
  return -std::max(repulsive, 0.0);  // the total normal force is never attractive
}

}  // namespace

double of_damping(double damping) {
  if (!(damping >= 0.0) || !std::isfinite(damping)) {
    throw std::invalid_argument("damping must be a finite number >= 0, got " + std::to_string(damping));
  }
  double x = 0.0, u = 1.0;  // overlap and its rate, in the units above
  const double h = kStep;
  for (long k = 0; k < 100'000'000; ++k) {
    const double a1 = acceleration(x, u, damping);
    const double x2 = x + 0.5 * h * u, u2 = u + 0.5 * h * a1, a2 = acceleration(x2, u2, damping);
    const double x3 = x + 0.5 * h * u2, u3 = u + 0.5 * h * a2, a3 = acceleration(x3, u3, damping);
    const double x4 = x + h * u3, u4 = u + h * a3, a4 = acceleration(x4, u4, damping);
    x += h / 6.0 * (u + 2.0 * u2 + 2.0 * u3 + u4);
    u += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (u < 0.0) {
      // Separating: once the clamp holds the force at zero it stays there (|X'| cannot fall and
      // X^(5/4) only shrinks), so the sphere coasts out at this speed; likewise at X = 0.
      if (x <= 0.0 || acceleration(x, u, damping) == 0.0) return -u;
    }
  }
  throw std::runtime_error("restitution integration did not end (c = " + std::to_string(damping) + ")");
}

double smallest_reachable() {
  static const double e = of_damping(kLargestDamping);
  return e;
}

double damping_for(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("a restitution coefficient in (0, 1], got " + std::to_string(restitution));
  }
  if (restitution == 1.0) return 0.0;
  if (restitution < smallest_reachable()) {
    throw std::invalid_argument("a restitution coefficient of at least " + std::to_string(smallest_reachable()) +
                                " (that of damping " + std::to_string(kLargestDamping) + "), got " +
                                std::to_string(restitution));
  }
  // A scene is parsed again by every command that reads its run.h5: each e is solved once.
  static std::mutex guard;
  static std::map<double, double> solved;
  const std::lock_guard<std::mutex> lock(guard);
  if (const auto known = solved.find(restitution); known != solved.end()) return known->second;
  // e(c) falls monotonically from 1 at c = 0.
  double low = 0.0, high = kLargestDamping;
  while (high - low > 1e-8) {
    const double middle = 0.5 * (low + high);
    (of_damping(middle) > restitution ? low : high) = middle;
  }
  return solved[restitution] = 0.5 * (low + high);
}

}  // namespace sandpile::restitution
