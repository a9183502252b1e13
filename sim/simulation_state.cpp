// Simulation's state out and back in, for checkpoints. Copies what the time loop reads, so a
// run continued from a state repeats the uninterrupted run bit for bit (same rebuild schedule,
// same contact order, same history).
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/simulation.hpp"

namespace sandpile {

SimulationState Simulation::export_state() const {
  SimulationState s;
  s.time = time_;
  s.time_step = time_step_;
  s.step = step_;
  s.rebuilds = rebuilds_;
  s.initial_count = initial_count_;
  s.rebuild_requested = rebuild_requested_;
  s.particles = particles_;
  s.pairs = pairs_;
  s.wall_contacts = wall_contacts_;
  s.positions_at_rebuild = positions_at_rebuild_;
  s.last_rebuild_time = last_rebuild_time_;
  for (const Wall& w : walls_) s.wall_removed.push_back(is_active(w, time_) ? 0 : 1);
  if (inserter_) s.insertion = inserter_->progress();
  return s;
}

void Simulation::import_state(const SimulationState& s) {
  auto refuse = [](const std::string& what) {
    throw std::runtime_error("the saved state does not fit this scene: " + what);
  };
  const std::size_t n = s.particles.size();
  if (s.time_step != time_step_) refuse("its time step differs");
  if (s.wall_removed.size() != walls_.size()) refuse("it has a different number of walls");
  if (s.positions_at_rebuild.size() != n) refuse("positions at the last rebuild do not match the particles");
  if (!inserter_ && (s.insertion.inserted != 0 || s.insertion.last_event != -1)) {
    refuse("it has inserted spheres, and this scene has no [insertion]");
  }
  if (n > s.initial_count + s.insertion.inserted) refuse("more particles than it started with and inserted");
  for (std::uint32_t id : s.particles.id) {
    if (id >= s.initial_count + s.insertion.inserted) refuse("a particle id beyond those started with and inserted");
  }
  for (const ContactList* list : {&s.pairs, &s.wall_contacts}) {
    for (std::size_t c = 0; c < list->size(); ++c) {
      if (list->particle[c] >= n) refuse("a contact names a particle row that does not exist");
    }
    if (list->by_particle.size() != n + 1) refuse("a contact index does not match the particles");
  }
  // The kernels index these histories by contact: they must exist exactly where the scene's laws keep them.
  const std::pair<const ContactList*, const ContactEffects*> lists[] = {{&s.pairs, &effects_.particle_particle},
                                                                       {&s.wall_contacts, &effects_.particle_wall}};
  for (const auto& [list, effects] : lists) {
    if (list->tangential_displacement.size() != (effects->tangential ? list->size() : 0)) {
      refuse("its tangential histories do not match the scene's sliding friction");
    }
    if (list->rolling_spring.size() != (effects->epsd_rolling ? list->size() : 0) ||
        list->rolling_twist.size() != (effects->rolling_torsion ? list->size() : 0)) {
      refuse("its rolling springs do not match the scene's rolling model");
    }
  }
  for (std::size_t c = 0; c < s.pairs.size(); ++c) {
    if (s.pairs.other[c] >= n) refuse("a pair contact names a particle row that does not exist");
  }
  for (std::size_t c = 0; c < s.wall_contacts.size(); ++c) {
    if (s.wall_contacts.other[c] >= walls_.size()) refuse("a wall contact names a wall that does not exist");
  }
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    // Which walls are gone follows from the time; a state that disagrees belongs to another scene.
    if ((s.wall_removed[w] != 0) == is_active(walls_[w], s.time)) {
      refuse("wall " + walls_[w].name + " is " + (s.wall_removed[w] ? "gone" : "present") +
             " in the saved state but not at its time in this scene");
    }
  }
  if (inserter_) {
    // The stream's ids run on from the count the run started with, which the state keeps (the
    // spheres this Simulation was built from are the checkpoint's, poured ones included).
    inserter_.emplace(*scene_.insertion, std::uint32_t(s.initial_count), scene_.seed, scene_.material.density);
    inserter_->restore(s.insertion, s.time);
  }
  time_ = s.time;
  step_ = s.step;
  rebuilds_ = s.rebuilds;
  initial_count_ = s.initial_count;
  rebuild_requested_ = s.rebuild_requested;
  particles_ = s.particles;
  pairs_ = s.pairs;
  wall_contacts_ = s.wall_contacts;
  positions_at_rebuild_ = s.positions_at_rebuild;
  last_rebuild_time_ = s.last_rebuild_time;
  forces_.forget_step();  // the lists now hold the saved step's results
  kick_scales_.compute(particles_, 0.5 * time_step_);
  update_edge_cover(walls_, time_);
  place_walls(walls_, time_);
  active_walls_ = std::count_if(walls_.begin(), walls_.end(), [&](const Wall& w) { return is_active(w, time_); });
}

}  // namespace sandpile
