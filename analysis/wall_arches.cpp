#include "analysis/wall_arches.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "analysis/surface_profile.hpp"

namespace sandpile {
namespace {

// Union-find over heap particle indices, for the strong-chain clusters.
struct Clusters {
  std::vector<std::size_t> parent;
  explicit Clusters(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t root(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[root(a)] = root(b); }
};

}  // namespace

std::vector<WallRole> wall_roles(const std::vector<Wall>& walls) {
  std::vector<WallRole> roles;
  for (const Wall& w : walls) {
    const Vec3 n = w.normal.cwiseAbs();
    if (w.shape == WallShape::rectangle && n.z() > 1.0 - 1e-9) roles.push_back(WallRole::plate);
    else if (w.shape == WallShape::plane && n.y() > 1.0 - 1e-9) roles.push_back(WallRole::front_rear);
    else if (w.shape == WallShape::plane && n.x() > 1.0 - 1e-9) roles.push_back(WallRole::side);
    else if (w.shape == WallShape::plane && w.normal.z() > 1.0 - 1e-9) roles.push_back(WallRole::floor);
    else roles.push_back(WallRole::other);
  }
  return roles;
}

ArchAnalysis analyse_arches(const Frame& frame, const PlateGeometry& plate, const std::vector<WallRole>& roles,
                            double density, const Vec3& gravity, int thickness_bins) {
  ArchAnalysis out;
  std::unordered_map<std::int64_t, std::size_t> heap_index;  // id -> 0..n-1
  const double g = gravity.norm();
  const Vec3 up = g > 0 ? Vec3(-gravity / g) : Vec3::UnitZ();
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!on_plate(plate, frame.position[i])) continue;
    heap_index.emplace(frame.id[i], heap_index.size());
    const double r = frame.radius[i];
    out.heap_weight += density * 4.0 / 3.0 * std::numbers::pi * r * r * r * g;
  }
  out.heap_particles = heap_index.size();
  if (out.heap_particles == 0 || out.heap_weight <= 0.0) return out;

  // Weight shares: the upward part of every wall force on a heap sphere, by wall role.
  double plate_up = 0, front_rear_up = 0, side_up = 0;
  double total_normal = 0.0;
  std::size_t heap_contacts = 0;
  for (const FrameContact& c : frame.contacts) {
    if (!c.with_wall || !heap_index.count(c.a)) continue;
    const double lift = (c.normal_force + c.tangential_force).dot(up);
    const WallRole role = c.b >= 0 && std::size_t(c.b) < roles.size() ? roles[c.b] : WallRole::other;
    if (role == WallRole::plate) plate_up += lift;
    else if (role == WallRole::front_rear) front_rear_up += lift;
    else if (role == WallRole::side) side_up += lift;
    total_normal += c.normal_force.norm();
    ++heap_contacts;
  }
  out.plate_share = plate_up / out.heap_weight;
  out.front_rear_share = front_rear_up / out.heap_weight;
  out.side_share = side_up / out.heap_weight;
  out.other_share = 1.0 - out.plate_share - out.front_rear_share - out.side_share;

  // Across the thickness: mean normal force of pair contacts among heap spheres, by contact y.
  const bool walls_known = std::isfinite(plate.y_min) && std::isfinite(plate.y_max) && plate.y_max > plate.y_min;
  std::vector<double> sum(thickness_bins, 0.0), count(thickness_bins, 0.0);
  std::vector<const FrameContact*> pairs;
  for (const FrameContact& c : frame.contacts) {
    if (c.with_wall || !heap_index.count(c.a) || !heap_index.count(c.b)) continue;
    pairs.push_back(&c);
    total_normal += c.normal_force.norm();
    ++heap_contacts;
    if (walls_known && thickness_bins > 0) {
      const double f = (c.point.y() - plate.y_min) / (plate.y_max - plate.y_min);
      const int bin = std::clamp(int(f * thickness_bins), 0, thickness_bins - 1);
      sum[bin] += c.normal_force.norm();
      count[bin] += 1.0;
    }
  }
  if (walls_known) {
    for (int b = 0; b < thickness_bins; ++b) {
      out.thickness_bin_centres.push_back(plate.y_min + (b + 0.5) * (plate.y_max - plate.y_min) / thickness_bins);
      out.mean_normal_force_by_thickness.push_back(count[b] > 0 ? sum[b] / count[b] : 0.0);
    }
  }

  // Strong chains: contacts above the mean normal force, clustered through shared spheres.
  const double mean_normal = heap_contacts ? total_normal / double(heap_contacts) : 0.0;
  Clusters clusters(out.heap_particles);
  std::vector<bool> in_chain(out.heap_particles, false), on_front_rear(out.heap_particles, false);
  std::vector<double> chain_force(out.heap_particles, 0.0);
  double strong_total = 0.0;
  for (const FrameContact* c : pairs) {
    const double f = c->normal_force.norm();
    if (f <= mean_normal) continue;
    const std::size_t a = heap_index.at(c->a), b = heap_index.at(c->b);
    clusters.join(a, b);
    in_chain[a] = in_chain[b] = true;
    chain_force[a] += f;  // booked on one end; summed per cluster below
    strong_total += f;
    ++out.strong_contacts;
  }
  for (const FrameContact& c : frame.contacts) {
    if (!c.with_wall || !heap_index.count(c.a) || c.normal_force.norm() <= mean_normal) continue;
    const WallRole role = c.b >= 0 && std::size_t(c.b) < roles.size() ? roles[c.b] : WallRole::other;
    const std::size_t a = heap_index.at(c.a);
    if (role == WallRole::front_rear) on_front_rear[a] = true;
    in_chain[a] = true;
    chain_force[a] += c.normal_force.norm();
    strong_total += c.normal_force.norm();
    ++out.strong_contacts;
  }
  std::unordered_map<std::size_t, std::pair<bool, double>> by_root;  // touches front/rear, force
  for (std::size_t i = 0; i < out.heap_particles; ++i) {
    if (!in_chain[i]) continue;
    auto& cluster = by_root[clusters.root(i)];
    cluster.first = cluster.first || on_front_rear[i];
    cluster.second += chain_force[i];
  }
  double front_rear_force = 0.0;
  for (const auto& [root, cluster] : by_root) {
    ++out.clusters;
    if (cluster.first) {
      ++out.clusters_on_front_rear;
      front_rear_force += cluster.second;
    }
  }
  out.strong_force_share = total_normal > 0 ? strong_total / total_normal : 0.0;
  out.front_rear_cluster_force_share = strong_total > 0 ? front_rear_force / strong_total : 0.0;
  return out;
}

}  // namespace sandpile
