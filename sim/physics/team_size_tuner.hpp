#pragma once
// Whether a step runs on the whole thread team or on one thread, chosen by measured step time.
// A team pays for itself only when each thread has enough rows: it costs a few microseconds a
// step to wake and synchronise, and every pair that reaches across the split between two
// threads' rows passes cache lines between their cores (docs/PERFORMANCE.md). Where that
// balance lies depends on the machine and on the scene as it evolves (2000 spheres falling
// into the box, a few hundred left on the plate), so it is measured: from time to time the
// tuner times a few hundred steps of the current choice, then as many of the other, and keeps
// the faster. Results do not depend on it: any thread count gives the same bits.
#include <algorithm>
#include <cstdint>

namespace sandpile {

class TeamSizeTuner {
 public:
  static constexpr std::uint64_t kPeriod = 8192;  // steps between two trials, at first;
  static constexpr std::uint64_t kLongestPeriod = 4 * kPeriod;  // doubled after each that changes nothing
  static constexpr std::uint64_t kTrial = 512;    // steps timed for each choice in a trial
  static constexpr double kMargin = 0.03;         // the other choice must save this fraction to win

  // The team for the next step, given the largest worth waking (ForceComputation::team_size).
  int team(int largest) {
    if (largest != largest_) {  // another scene size or thread count: try again from the whole team
      largest_ = largest;
      whole_team_ = true;
      period_ = kPeriod;
      start(Phase::timing_current);
    }
    if (largest_ <= 1) return 1;
    return whole_team_this_step() ? largest_ : 1;
  }
  // After each step: how long it took (seconds of wall time), and whether it rebuilt the
  // neighbour lists. A trial times only steps that did not: a rebuild costs several steps, and
  // the few that fall into a trial would swing it more than the choice does.
  void record(double seconds, bool rebuilt = false) {
    if (largest_ <= 1) return;
    if (!whole_team_this_step()) ++steps_on_one_thread_;
    if (rebuilt && phase_ != Phase::waiting) return;
    ++steps_;
    switch (phase_) {
      case Phase::waiting:
        if (steps_ >= period_) start(Phase::timing_current);
        break;
      case Phase::timing_current:
        current_seconds_ += seconds;
        if (steps_ >= kTrial) start(Phase::timing_other);
        break;
      case Phase::timing_other:
        other_seconds_ += seconds;
        if (steps_ >= kTrial) {
          const bool switch_over = other_seconds_ < (1.0 - kMargin) * current_seconds_;
          if (switch_over) whole_team_ = !whole_team_;
          // A trial costs its slower half: a choice that keeps winning is tried less often.
          period_ = switch_over ? kPeriod : std::min(2 * period_, kLongestPeriod);
          start(Phase::waiting);
        }
        break;
    }
  }
  bool whole_team() const { return whole_team_; }
  // Steps run on one thread though more were allowed (for the run's summary).
  std::uint64_t steps_on_one_thread() const { return steps_on_one_thread_; }

 private:
  enum class Phase { waiting, timing_current, timing_other };
  bool whole_team_this_step() const { return phase_ == Phase::timing_other ? !whole_team_ : whole_team_; }
  void start(Phase phase) {
    phase_ = phase;
    steps_ = 0;
    if (phase == Phase::timing_current) current_seconds_ = 0.0, other_seconds_ = 0.0;
  }

  int largest_ = 0;
  bool whole_team_ = true;
  Phase phase_ = Phase::timing_current;
  std::uint64_t steps_ = 0, steps_on_one_thread_ = 0, period_ = kPeriod;
  double current_seconds_ = 0.0, other_seconds_ = 0.0;
};

}  // namespace sandpile
