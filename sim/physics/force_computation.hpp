#pragma once
// Evaluates every candidate contact and gathers the forces onto the particles. Each contact is
// computed once and written to its own slot; each particle then sums its own slots in a fixed
// order (the contacts' order in the list, then its walls). That has no data races under OpenMP
// and gives bit-identical results for any thread count. On the steps whose contacts nobody
// reads, each thread instead adds each contact to both bodies' sums as it goes, in the same
// order, so the same bits come out without the store and the gather, for every row whose whole
// sum its thread forms: all rows on one thread, all but the first few of each block in a team
// (those that a lower block's pairs reach: the block below adds its pairs into them, and their
// own thread the rest after a barrier; sum_in_team).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_kernels.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/effects.hpp"
#include "sim/physics/integrator.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/sum_row.hpp"
#include "sim/physics/wall.hpp"
#include "sim/physics/work_share.hpp"

namespace sandpile {

class ForceComputation {
 public:
  ForceComputation(const Effects& effects, const ContactParameters& particle_particle,
                   const ContactParameters& particle_wall, const Vec3& gravity);
  // The half-step kick that follows the forces in velocity Verlet (integrator.hpp).
  struct Kick {
    const KickScales* scales;
    bool rolling_friction;
  };
  // The forces, then (given `then_kick`) the kick, which each particle takes in the gather's
  // pass, right after its forces are summed: the contact kernels and the gather share one
  // thread team, as one team costs a few microseconds to wake (docs/PERFORMANCE.md).
  //
  // Without `keep_contact_results`, a step may leave each contact's forces, overlap and rolling
  // resistance in the lists as they were (they are then stale; the d_t is always kept): it adds
  // the contacts straight into the particles' sums, and stores only those a team's gather still
  // needs. Keep them for a step whose contacts someone reads (output, observables:
  // sim/run_cadence.hpp); the guard reads the deepest overlap noted instead. The particles'
  // forces are the same to the bit either way, and so is everything the next steps compute.
  void compute(ParticleArrays& particles, ContactList& pairs, ContactList& wall_contacts,
               const std::vector<Wall>& walls, double time_step, const Kick* then_kick = nullptr,
               bool keep_contact_results = true);
  // Whether compute_in_team() can do the whole of compute(): not under the EPSD rolling model,
  // whose spring pass comes between the contacts and the gather.
  bool fits_in_team() const { return !pair_rolling_springs_ && !wall_rolling_springs_; }
  // compute() for every thread of an enclosing team (which shares out the work); needs fits_in_team().
  // Each thread times its work there, and the split of the next step follows (TeamBalance).
  void compute_in_team(ParticleArrays& particles, ContactList& pairs, ContactList& wall_contacts,
                       const std::vector<Wall>& walls, double time_step, const Kick* then_kick,
                       bool keep_contact_results = true);
  // By one thread, before a step: re-splits the work from the last step's timings, and forgets
  // the last step's deepest overlap.
  void begin_step(int team, const ParticleArrays& particles, const ContactList& pairs,
                  const ContactList& wall_contacts) {
    size_thread_sums(team);
    kernel_balance_.update(team);
    particle_balance_.update(team);
    if (!kernel_split_.fits(team, particles, pairs, wall_contacts, kernel_balance_)) {
      split_kernel_rows(team, particles, pairs, wall_contacts);
    }
    forget_step();
  }
  // As if no step had been computed yet (a state put back from a checkpoint has stored contacts).
  void forget_step() {
    summed_team_ = 0;
  }
  // Whether this step's contacts went straight into the force sums (sum_in_team): the lists then
  // hold the forces and overlaps of an earlier step, and deepest_summed_overlap() stands in for
  // their overlaps.
  bool summed_step() const { return summed_team_ > 0; }
  // The deepest overlap of this step's summed contacts, pairs and walls (m; 0 if none touches).
  double deepest_summed_overlap() const {
    double deepest = 0.0;
    for (int t = 0; t < summed_team_; ++t) deepest = std::max(deepest, thread_sums_[t].deepest_overlap);
    return deepest;
  }
  // The calling thread's share of the particle rows in the gather and kicks, by their work and
  // the thread's speed there; a step kicks, drifts and gathers the same rows on the same thread.
  RowShare particle_share(const ParticleArrays& particles, const ContactList& pairs,
                          const ContactList& wall_contacts) const;
  // The rows the calling thread kicks and drifts first in a step: those it will kick last in it,
  // which depends on whether the step keeps its contacts' results.
  RowShare first_pass_share(const ParticleArrays& particles, const ContactList& pairs,
                            const ContactList& wall_contacts, bool keep_contact_results) const;
  // Its share of the rows whose contacts it evaluates, balanced for the contact kernels.
  RowShare kernel_share(const ParticleArrays& particles, const ContactList& pairs,
                        const ContactList& wall_contacts) const;
  // Where block t of the rows kernel_share() splits over a team of `team` starts (t = 0 .. team):
  // as split_kernel_rows() left it for this team and these lists, else searched for.
  std::int64_t kernel_share_start(int t, int team, const ParticleArrays& particles, const ContactList& pairs,
                                  const ContactList& wall_contacts) const;
  // The team compute() wakes: one thread for a handful of rows, where waking more costs more.
  static int team_size(const ParticleArrays& particles, const ContactList& pairs, const ContactList& wall_contacts);

 private:
  // Whether compute_in_team() adds the contacts into the force sums as it goes (sum_in_team).
  static bool sums_in_team(const ParticleArrays& particles, const ContactList& pairs, bool keep_contact_results);
  // compute_in_team() when the contacts' results need not be kept.
  void sum_in_team(ParticleArrays& particles, ContactList& pairs, ContactList& wall_contacts,
                   const std::vector<Wall>& walls, double time_step, const Kick* then_kick);
  // The kick follows the force sums a few dozen rows at a time: the rows it reads are still in
  // the core's first-level cache, and its vectorised loop has rows enough to fill the vectors.
  static constexpr std::int64_t kKickRows = 64;

  // Each thread's force sums as sum_in_team forms them: row first + k in rows[k], for the rows
  // it sums this step (rows only grows, so its tail may be stale), in memory that thread alone
  // writes; the thread above reads the rows summed ahead for it after the barrier. Scratch of
  // the computation, not state of the particles. (One array shared by the team ran as fast:
  // "Optimisations tried" in docs/PERFORMANCE.md.)
  struct alignas(kCacheLine) ThreadSums {
    std::vector<SumRow> rows;
    std::int64_t first = 0;
    double deepest_overlap = 0.0;  // of the contacts it summed this step (m)
  };
  std::vector<ThreadSums> thread_sums_;
  // Before a team: one ThreadSums for each of its threads (each sizes its own rows).
  void size_thread_sums(int team) {
    if (thread_sums_.size() < std::size_t(team)) thread_sums_.resize(team);
  }

  ContactParameters particle_particle_, particle_wall_;
  Vec3 gravity_;
  contact_kernels::Kernels stored_;  // the scene's kernels, results stored for the gather
  contact_kernels::Kernels summed_;  // and adding them into the force sums (sum_in_team)
  bool pair_rolling_springs_, wall_rolling_springs_;  // the EPSD rolling model (rolling_springs.hpp)
  TeamBalance kernel_balance_, particle_balance_;  // how the rows are split over the team in each phase

  // The block starts of kernel_share(), found by one thread when the split or the lists may have
  // changed (when TeamBalance moves the split, every kWindow steps; a new team; every compute():
  // after each rebuild, and each step of the EPSD path) rather than by every thread twice a
  // step: each start is a binary search over the rows' work, and on 450 spheres on two threads
  // the searches held each thread some 4% of its step. A split that went stale (lists rebuilt to the same sizes
  // without split_kernel_rows) would still tile the rows, and any tiling gives the same bits.
  struct KernelSplit {
    int team = 0;  // 0: none kept
    std::int64_t rows = 0;
    std::size_t pairs = 0, wall_contacts = 0;
    std::uint64_t balance_changes = 0;
    std::array<std::int64_t, TeamBalance::kMaxTeam + 1> start{};
    bool fits(int team_size, const ParticleArrays& particles, const ContactList& pair_list,
              const ContactList& wall_list, const TeamBalance& balance) const {
      return team == team_size && rows == std::int64_t(particles.size()) && pairs == pair_list.size() &&
             wall_contacts == wall_list.size() && balance_changes == balance.changes();
    }
  };
  KernelSplit kernel_split_;
  // By one thread, outside the team: kernel_split_ for a team of `team` on these lists.
  void split_kernel_rows(int team, const ParticleArrays& particles, const ContactList& pairs,
                         const ContactList& wall_contacts);
  // The search itself.
  std::int64_t search_kernel_share_start(int t, int team, const ParticleArrays& particles, const ContactList& pairs,
                                         const ContactList& wall_contacts) const;
  // Written by rank 0 of the team: how many threads summed this step's contacts (0: none did).
  // Each noted its deepest overlap in its own ThreadSums, so no line is shared while the team works.
  int summed_team_ = 0;
};

}  // namespace sandpile
