#pragma once
// One DEM run's state and its time loop step. Owns the particles, the walls, the Verlet lists
// with their contact history, and the force computation instantiated for the scene's effects.
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/insertion.hpp"
#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/effects.hpp"
#include "sim/physics/force_computation.hpp"
#include "sim/physics/integrator.hpp"
#include "sim/physics/team_size_tuner.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/resident_team.hpp"
#include "sim/scene/scene.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

// Everything a run needs to continue bit for bit (a checkpoint): rows in their current order,
// the Verlet lists with their history and last results, and the rebuild bookkeeping. Filled by
// Simulation::export_state and taken back by import_state (sim/simulation_state.cpp).
struct SimulationState {
  double time = 0.0, time_step = 0.0;
  std::uint64_t step = 0, rebuilds = 0;
  std::size_t initial_count = 0;
  bool rebuild_requested = false;
  ParticleArrays particles;
  ContactList pairs, wall_contacts;
  RowVector<Vec3> positions_at_rebuild;
  double last_rebuild_time = 0.0;  // where the moving walls were at the last rebuild follows from it
  std::vector<std::uint8_t> wall_removed;  // per scene wall: 1 once it is gone (gates opened)
  InsertionProgress insertion;  // how far the scene's stream has got (nothing without one)
};

class Simulation {
 public:
  // `particles` are the initial spheres (initial_particles(scene)); ids follow their order.
  Simulation(const Scene& scene, const std::vector<ParticleSpec>& particles, double time_step);

  // One velocity-Verlet step. A step whose contacts nobody reads afterwards may pass
  // keep_contact_results = false: on one thread it then leaves the contacts' forces, overlaps
  // and rolling resistances stale (ForceComputation::compute), which saves their store and
  // the gather. The particles and every later step are the same to the bit either way.
  void advance(bool keep_contact_results = true);
  void request_rebuild();  // rebuild the lists before the next force computation
  // Every later step on the whole thread team, without the tuner's trials of one thread: for
  // benches that time the team itself (the results are the same to the bit either way).
  void run_whole_team_always() { whole_team_always_ = true; }

  double time() const { return time_; }
  double time_step() const { return time_step_; }
  std::uint64_t step() const { return step_; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  // Steps that ran on one thread though the team had more (TeamSizeTuner found one faster).
  std::uint64_t steps_on_one_thread() const { return team_tuner_.steps_on_one_thread(); }
  std::size_t initial_count() const { return initial_count_; }
  // Every id the run can give: the start's spheres and the stream's, inserted or still to come
  // (run.h5 holds a row for each from the first frame).
  std::size_t id_count() const { return initial_count_ + (inserter_ ? inserter_->planned() : 0); }
  // The scene's stream (nothing without an [insertion]): how many it has placed, of how many.
  const Inserter* inserter() const { return inserter_ ? &*inserter_ : nullptr; }
  const Effects& effects() const { return effects_; }
  const Scene& scene() const { return scene_; }
  const ParticleArrays& particles() const { return particles_; }
  const ContactList& pair_contacts() const { return pairs_; }
  const ContactList& wall_contacts() const { return wall_contacts_; }
  // Whether the contact lists hold the last step's forces and overlaps: false after a step that
  // summed its contacts as it went (advance(false)), whose deepest overlap (m, pairs and walls)
  // is then deepest_summed_overlap().
  bool contact_results_current() const { return !forces_.summed_step(); }
  double deepest_summed_overlap() const { return forces_.deepest_summed_overlap(); }
  const std::vector<Wall>& walls() const { return walls_; }
  const ContactParameters& particle_particle() const { return particle_particle_; }
  const ContactParameters& particle_wall() const { return particle_wall_; }

  SimulationState export_state() const;
  // Replaces the whole state; throws std::runtime_error if it does not fit this scene.
  void import_state(const SimulationState& state);

  // For tests and experiments that set up a state by hand (rows are current rows).
  ParticleArrays& mutable_particles() { return particles_; }

 private:
  void rebuild();
  // Rebuilds the neighbour lists when asked to or when some particle has moved half the skin
  // since the last rebuild, then computes the forces (and, given one, the kick that follows them).
  void compute_forces(bool moved_half_skin, const ForceComputation::Kick* then_kick = nullptr,
                      bool keep_contact_results = true);
  double half_skin_squared() const { return 0.25 * skin_ * skin_; }  // (skin / 2)^2: the rebuild trigger
  void remove_expired_walls();
  std::size_t active_wall_count(double time) const;
  bool walls_travelled_half_skin() const;  // since the last rebuild, by the end of this step
  void insert_due_spheres();  // at the step's end (time_), before its forces

  Scene scene_;  // a copy: the run outlives whoever parsed it
  Effects effects_;
  ContactParameters particle_particle_, particle_wall_;
  ForceComputation forces_;
  std::vector<Wall> walls_;
  ParticleArrays particles_;
  ContactList pairs_, wall_contacts_;
  RowVector<Vec3> positions_at_rebuild_;
  double last_rebuild_time_ = 0.0;
  bool walls_move_ = false;       // some wall moves: placed every step (still walls never are)
  bool walls_translate_ = false;  // some wall moves along: its travel can call for a rebuild
  TeamSizeTuner team_tuner_;  // the whole team or one thread, by measured step time
  ResidentTeamSlot resident_team_;  // the threads of its steps on a team, awake between steps
  KickScales kick_scales_;  // of the rows as the last rebuild (or restore) left them
  std::optional<Inserter> inserter_;  // the scene's [insertion]; empty (and never visited) without one
  double time_step_, time_ = 0.0, skin_;
  std::uint64_t step_ = 0, rebuilds_ = 0;
  std::size_t initial_count_ = 0, active_walls_ = 0;
  bool rolling_friction_;  // either pairing has the constant torque: the kicks then stop spins
  bool rebuild_requested_ = true;
  bool whole_team_always_ = false;
};

}  // namespace sandpile
