#include "sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "sim/physics/contact_history.hpp"
#include "sim/physics/integrator.hpp"
#include "sim/physics/neighbor_search.hpp"
#include "sim/physics/parallel.hpp"

namespace sandpile {
namespace {

Effects effects_of(const Scene& scene) {
  Effects e;
  e.particle_particle = ContactEffects::from(scene.particle_particle);
  e.particle_wall = ContactEffects::from(scene.particle_wall);
  e.gravity = !scene.gravity.isZero(0.0);
  e.wall_count = int(scene.walls.size());
  return e;
}

}  // namespace

Simulation::Simulation(const Scene& scene, const std::vector<ParticleSpec>& particles,
                       double time_step)
    : scene_(scene),
      effects_(effects_of(scene)),
      particle_particle_(ContactParameters::from(scene.material, scene.particle_particle)),
      particle_wall_(ContactParameters::from(scene.material, scene.particle_wall)),
      forces_(effects_, particle_particle_, particle_wall_, scene.gravity),
      walls_(scene.walls),
      time_step_(time_step),
      skin_(scene.neighbor_skin),
      rolling_friction_(effects_.particle_particle.constant_rolling() || effects_.particle_wall.constant_rolling()) {
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const ParticleSpec& s = particles[k];
    particles_.add(std::uint32_t(k), s.position, s.velocity, s.angular_velocity, 0.5 * s.diameter,
                   scene.material.density);
  }
  initial_count_ = particles_.size();
  if (scene.insertion) {
    inserter_.emplace(*scene.insertion, std::uint32_t(initial_count_), scene.seed, scene.material.density);
  }
  link_coplanar_rectangles(walls_);
  update_edge_cover(walls_, time_);
  place_walls(walls_, time_);
  walls_move_ = std::any_of(walls_.begin(), walls_.end(), [](const Wall& w) { return w.motion.moves(); });
  walls_translate_ = std::any_of(walls_.begin(), walls_.end(), [](const Wall& w) { return w.motion.translates(); });
  active_walls_ = active_wall_count(time_);
  compute_forces(false);  // Verlet's first kick needs the forces at t = 0 (a first rebuild is requested)
}

void Simulation::request_rebuild() { rebuild_requested_ = true; }

void Simulation::advance(bool keep_contact_results) {
  const ForceComputation::Kick second_half{&kick_scales_, rolling_friction_};
  // A step that keeps its neighbour lists runs in one thread team: kick, drift and the rebuild
  // test, then (every thread having the test's answer) the forces and the second kick. A step
  // that rebuilds (a sphere moved half the skin, a wall goes, or a rebuild was asked for) leaves
  // the team after the test: the rebuild runs its own teams.
  if (walls_move_) place_walls(walls_, time_ + time_step_);  // the forces below are those at the step's end
  if (walls_travelled_half_skin()) rebuild_requested_ = true;
  // New spheres join at the step's end, before its forces: the lists are rebuilt for them.
  const bool inserting = inserter_ && inserter_->due(time_ + time_step_);
  if (inserting) rebuild_requested_ = true;
  const bool lists_go = rebuild_requested_ || !forces_.fits_in_team() ||
                        active_wall_count(time_ + time_step_) != active_walls_;
  bool moved = false;
  const double started = omp_get_wtime();
  const int allowed = ForceComputation::team_size(particles_, pairs_, wall_contacts_);
  const int team = whole_team_always_ ? allowed : team_tuner_.team(allowed);
  const ThreadCap cap(team);  // the whole step, a rebuild too, on that team
  const InstalledTeam installed(team > 1 ? resident_team_.get(team) : nullptr);
  forces_.begin_step(team, particles_, pairs_, wall_contacts_);
  in_team(team, [&] {
    const RowShare mine = forces_.first_pass_share(particles_, pairs_, wall_contacts_, keep_contact_results);
    const bool moved_here = kick_drift_and_test_in_team(particles_, mine, kick_scales_, time_step_, rolling_friction_,
                                                        positions_at_rebuild_, half_skin_squared(), moved);
    if (!moved_here && !lists_go) {
      forces_.compute_in_team(particles_, pairs_, wall_contacts_, walls_, time_step_, &second_half,
                              keep_contact_results);
    }
  });
  time_ += time_step_;
  ++step_;
  const bool rebuilt = moved || lists_go;
  if (inserting) insert_due_spheres();
  if (rebuilt) {
    remove_expired_walls();
    compute_forces(moved, &second_half, keep_contact_results);
  }
  team_tuner_.record(omp_get_wtime() - started, rebuilt);
}

void Simulation::insert_due_spheres() {
  // The step's closing half kick adds g dt/2 to a sphere no contact touches (a new one touches
  // nothing): given the stream's velocity less that, it has the stream's velocity at its start.
  const Vec3 velocity = scene_.insertion->spec.velocity - 0.5 * time_step_ * scene_.gravity;
  inserter_->insert(time_, particles_, walls_, velocity);
}

bool Simulation::walls_travelled_half_skin() const {
  if (!walls_translate_) return false;
  // A sphere and a wall each within half the skin of where they were at the rebuild cannot have
  // met unseen. Rotation about a wall's own axis leaves its surface in place.
  for (const Wall& w : walls_) {
    if (!w.motion.translates()) continue;
    const double travelled = std::abs(w.motion.travel(time_ + time_step_) - w.motion.travel(last_rebuild_time_)) *
                             w.motion.velocity.norm();
    if (travelled * travelled > half_skin_squared()) return true;
  }
  return false;
}

std::size_t Simulation::active_wall_count(double time) const {
  return std::count_if(walls_.begin(), walls_.end(), [&](const Wall& w) { return is_active(w, time); });
}

void Simulation::remove_expired_walls() {
  const std::size_t active = active_wall_count(time_);
  if (active == active_walls_) return;
  active_walls_ = active;
  update_edge_cover(walls_, time_);
  rebuild_requested_ = true;  // a removed wall is never visited again
}

void Simulation::compute_forces(bool moved_half_skin, const ForceComputation::Kick* then_kick,
                                bool keep_contact_results) {
  if (rebuild_requested_ || moved_half_skin) rebuild();
  forces_.compute(particles_, pairs_, wall_contacts_, walls_, time_step_, then_kick, keep_contact_results);
}

void Simulation::rebuild() {
  // The old rows and histories stay until they are carried into the new lists.
  const RowVector<std::uint32_t> old_ids = particles_.id;
  const ContactList old_pairs = pairs_.take_history(), old_wall_contacts = wall_contacts_.take_history();

  std::vector<bool> keep(particles_.size(), true);
  if (scene_.sink_below_height) {
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      keep[i] = particles_.position[i].z() >= *scene_.sink_below_height;
    }
  }
  double largest_radius = 0.0;
  for (double r : particles_.radius) largest_radius = std::max(largest_radius, r);
  const CellIndex cells = sort_by_cell(particles_, 2.0 * largest_radius + skin_, keep);
  const std::vector<std::uint32_t> row_of_id = rows_of_ids(particles_.id, old_ids);

  find_pair_candidates(particles_, cells, skin_, pairs_);
  count_touching(particles_, pairs_);
  pairs_.prepare(effects_.particle_particle);
  pairs_.index_by_particle(particles_.size());
  pairs_.index_by_other(particles_.size());
  carry_history(old_pairs, old_ids, row_of_id, pairs_, true);

  find_wall_candidates(particles_, walls_, time_, skin_, wall_contacts_);
  wall_contacts_.prepare(effects_.particle_wall);
  wall_contacts_.index_by_particle(particles_.size());
  carry_history(old_wall_contacts, old_ids, row_of_id, wall_contacts_, false);

  positions_at_rebuild_ = particles_.position;
  last_rebuild_time_ = time_;
  kick_scales_.compute(particles_, 0.5 * time_step_);
  rebuild_requested_ = false;
  ++rebuilds_;
}

}  // namespace sandpile
