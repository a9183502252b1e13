#pragma once
// Whether a step runs on the whole thread team or on one thread, chosen by measured step time.
// A team pays for itself only when each thread has enough rows: it costs a few microseconds a
// step to wake and synchronise, and every pair that reaches across the split between two
// threads' rows passes cache lines between their cores (docs/PERFORMANCE.md). Where that
// balance lies depends on the machine and on the scene as it evolves (2000 spheres falling
// into the box, a few hundred left on the plate), so it is measured: from time to time the
// tuner times a few hundred steps of the current choice, then as many of the other (fewer, once
// the other is clearly slower), and keeps the faster. Results do not depend on it: any thread
// count gives the same bits.
//
// Each half of a trial is costed by its median step, not its mean: on this shared machine the
// host takes a core away for milliseconds at a time, and a burst of slow steps in one half made
// a team that was x1.7 faster look the slower; the run then spent a whole period on one thread
// (a settled bed's 10 000-step bench, 1 run in 8 one day). A switch is checked soon, after
// kConfirmPeriod steps, so that a misjudged trial costs that many steps, not kPeriod.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandpile {

class TeamSizeTuner {
 public:
  static constexpr std::uint64_t kPeriod = 8192;  // steps between two trials, at first;
  static constexpr std::uint64_t kLongestPeriod = 4 * kPeriod;  // doubled after each that changes nothing
  static constexpr std::uint64_t kConfirmPeriod = kPeriod / 8;  // after a switch (then doubled likewise)
  static constexpr std::uint64_t kTrial = 512;    // steps timed for each choice in a trial
  static constexpr double kMargin = 0.03;         // the other choice must save this fraction to win
  // A trial's second half ends early, after kEarlyLook plain steps at least, once it costs over
  // kClearlySlower times the first half: a settled bed on two threads ran 1024 of its 20 000 steps
  // on one thread in its first two trials, each step about twice as long, though the team was
  // never in doubt. A closer call still gets the whole trial.
  static constexpr std::uint64_t kEarlyLook = 64;
  static constexpr double kClearlySlower = 1.25;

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
  // neighbour lists. A rebuild costs several steps, and how many fall into a trial is chance:
  // each choice is costed as its median plain step and its median rebuild, weighed by the share of
  // rebuilds both halves of the trial saw together.
  void record(double seconds, bool rebuilt = false) {
    if (largest_ <= 1) return;
    if (!whole_team_this_step()) ++steps_on_one_thread_;
    ++steps_;
    if (phase_ == Phase::waiting) {
      if (steps_ >= period_) start(Phase::timing_current);
      return;
    }
    Timing& t = phase_ == Phase::timing_current ? current_ : other_;
    (rebuilt ? t.rebuild_seconds : t.plain_seconds).push_back(seconds);
    // Plain steps: a half of rebuilds alone would be costed by them against the first half's mix.
    // Looked at every kLookEvery of them: each look finds the half's medians anew.
    if (phase_ == Phase::timing_other && other_.plain_seconds.size() >= kEarlyLook &&
        other_.plain_seconds.size() % kLookEvery == 0 && !rebuilt) {
      other_.settle();
      if (other_.cost(rebuild_share()) > kClearlySlower * current_.cost(rebuild_share())) {
        period_ = std::min(2 * period_, kLongestPeriod);
        start(Phase::waiting);
        return;
      }
    }
    if (steps_ < kTrial) return;
    if (phase_ == Phase::timing_current) {
      current_.settle();  // its steps are all in
      start(Phase::timing_other);
      return;
    }
    other_.settle();
    const bool switch_over = other_.cost(rebuild_share()) < (1.0 - kMargin) * current_.cost(rebuild_share());
    if (switch_over) whole_team_ = !whole_team_;
    // A trial costs its slower half: a choice that keeps winning is tried less often.
    period_ = switch_over ? kConfirmPeriod : std::min(2 * period_, kLongestPeriod);
    start(Phase::waiting);
  }
  bool whole_team() const { return whole_team_; }
  // Steps run on one thread though more were allowed (for the run's summary).
  std::uint64_t steps_on_one_thread() const { return steps_on_one_thread_; }

 private:
  static constexpr std::uint64_t kLookEvery = 8;
  enum class Phase { waiting, timing_current, timing_other };
  struct Timing {
    // Each step's wall time, plain steps and steps with a rebuild apart (in no particular order:
    // settle() reorders them).
    std::vector<double> plain_seconds, rebuild_seconds;
    double plain = 0.0, rebuild = 0.0;  // their medians, as settle() last found them
    void settle() {
      plain = median(plain_seconds);
      rebuild = median(rebuild_seconds);
    }
    // The step with a share `f` of rebuilds, from the medians (a side that saw only one kind of
    // step is costed by that kind alone).
    double cost(double f) const {
      const double p = plain_seconds.empty() ? rebuild : plain, r = rebuild_seconds.empty() ? plain : rebuild;
      return (1.0 - f) * p + f * r;
    }
    void clear() {
      plain_seconds.clear();  // their storage stays for the next trial
      rebuild_seconds.clear();
    }
    // The middle element (the upper of the two middle ones for an even count).
    static double median(std::vector<double>& v) {
      if (v.empty()) return 0.0;
      const auto middle = v.begin() + std::ptrdiff_t(v.size() / 2);
      std::nth_element(v.begin(), middle, v.end());
      return *middle;
    }
  };
  double rebuild_share() const {
    const std::size_t rebuilds = current_.rebuild_seconds.size() + other_.rebuild_seconds.size();
    const std::size_t all = rebuilds + current_.plain_seconds.size() + other_.plain_seconds.size();
    return all > 0 ? double(rebuilds) / double(all) : 0.0;
  }
  bool whole_team_this_step() const { return phase_ == Phase::timing_other ? !whole_team_ : whole_team_; }
  void start(Phase phase) {
    phase_ = phase;
    steps_ = 0;
    if (phase == Phase::timing_current) current_.clear(), other_.clear();
  }

  int largest_ = 0;
  bool whole_team_ = true;
  Phase phase_ = Phase::timing_current;
  std::uint64_t steps_ = 0, steps_on_one_thread_ = 0, period_ = kPeriod;
  Timing current_, other_;
};

}  // namespace sandpile
