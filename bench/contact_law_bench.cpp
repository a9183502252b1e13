// What the contact law's arithmetic costs on this core, with nothing else in the way: a batch of
// 64 touching pair contacts (PairBatch, sim/physics/pair_batch.hpp) whose inputs stay in the L1
// cache, evaluated over and over: the kinematics and the law (Hertz, damping, Mindlin tangential
// with history, rolling friction), as the pair kernel runs them, without the gathers of the
// spheres' state or the scatter of the forces. Beside it, this core's own roofs for the
// operations the law is made of, each timed on independent chains: a multiply and an add (the
// build contracts none into an FMA: -ffp-contract=off) on vectors held in registers, and a square
// root, a division and both together in `#pragma omp simd` loops, as the law is written.
// docs/PERFORMANCE.md ("Where the limit is") sets the law's time against the settled bed's step.
// Each is the median of --repeats timings. Writes one "name: value" line each (performance_study
// keeps them in data/performance/law_cost.txt). Not part of the test run.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/physics/pair_batch.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"

namespace {

using sandpile::PairBatch;
using sandpile::Vec3;

// One register of doubles: 512 bits where the build has AVX-512, else 256, and as many chains of
// them as leave room in the register file for the two constants (32 registers, or 16).
#ifdef __AVX512F__
typedef double Lanes __attribute__((vector_size(64)));
constexpr int kRegisterChains = 16;
#else
typedef double Lanes __attribute__((vector_size(32)));
constexpr int kRegisterChains = 12;
#endif
constexpr int kLanes = int(sizeof(Lanes) / sizeof(double));
constexpr int kSimdValues = 16 * 8;  // 16 chains of 8 lanes in the `omp simd` loops

double median_seconds(int repeats, const std::function<void()>& timed) {
  std::vector<double> each;
  for (int r = 0; r < repeats; ++r) {
    const double start = omp_get_wtime();
    timed();
    each.push_back(omp_get_wtime() - start);
  }
  std::nth_element(each.begin(), each.begin() + each.size() / 2, each.end());
  return each[each.size() / 2];
}

// kRegisterChains chains stepped `rounds` times. A local array indexed only by constants (the
// pack expansion) is split into registers, and nothing else sees it until the end: no stores in
// the loop. Without -ffast-math no round can be folded or skipped.
template <class Step, std::size_t... I>
void step_chains(long rounds, Step step, Lanes* out, std::index_sequence<I...>) {
  Lanes x[sizeof...(I)] = {(Lanes{} + (1.5 + 0.01 * double(I)))...};
  for (long r = 0; r < rounds; ++r) ((x[I] = step(x[I])), ...);
  ((out[I] = x[I]), ...);
}

// Nanoseconds per lane of one operation, timed over kRegisterChains independent chains of it
// held in registers (GCC's vector extensions).
template <class Step>
double ns_per_lane_in_registers(int repeats, long rounds, Step step) {
  Lanes out[kRegisterChains];
  const double seconds = median_seconds(repeats, [&] {
    step_chains(rounds, step, out, std::make_index_sequence<kRegisterChains>());
    asm volatile("" : : "r"(out) : "memory");
  });
  return seconds / (double(rounds) * kRegisterChains * kLanes) * 1e9;
}

// The same over an array in a `#pragma omp simd` loop, as the contact law is written: the form
// in which GCC vectorises std::sqrt (a vector of Lanes has no square root of its own).
template <class Step>
double ns_per_lane_in_simd_loop(int repeats, long rounds, Step step) {
  alignas(64) double chains[kSimdValues];
  for (int i = 0; i < kSimdValues; ++i) chains[i] = 1.5 + 0.01 * i;
  const double seconds = median_seconds(repeats, [&] {
    for (long r = 0; r < rounds; ++r) {
#pragma omp simd aligned(chains : 64)
      for (int i = 0; i < kSimdValues; ++i) chains[i] = step(chains[i]);
      asm volatile("" : : "r"(chains) : "memory");
    }
  });
  return seconds / (double(rounds) * kSimdValues) * 1e9;
}

// Each square root's result is scaled by this (a multiply, on another unit), so the operands
// settle near 1.7^2 = 2.89, a number of many mantissa bits: repeated alone, sqrt would reach 1.0
// exactly within some fifty rounds, an operand a unit might finish early.
constexpr double kRootScale = 1.7;

// A square root and a division on every lane together, over two arrays in one loop: the two
// alone summed if they wait for one unit, the slower alone if they run side by side.
double ns_per_lane_of_both(int repeats, long rounds) {
  alignas(64) double roots[kSimdValues], quotients[kSimdValues];
  for (int i = 0; i < kSimdValues; ++i) roots[i] = quotients[i] = 1.5 + 0.01 * i;
  const double seconds = median_seconds(repeats, [&] {
    for (long r = 0; r < rounds; ++r) {
#pragma omp simd aligned(roots, quotients : 64)
      for (int i = 0; i < kSimdValues; ++i) {
        roots[i] = std::sqrt(roots[i]) * kRootScale;
        quotients[i] = 1.000001 / quotients[i];
      }
      asm volatile("" : : "r"(roots), "r"(quotients) : "memory");
    }
  });
  return seconds / (double(rounds) * kSimdValues) * 1e9;
}

// A bed-like batch: spheres of the scene's first size and density, overlaps of tens of
// micrometres (what a few layers' weight presses into these soft spheres) along random normals,
// the relative velocities and spins of a slowly creeping bed, and tangential histories in the
// tangent plane from none up to 1.3 times the sliding cap (most lanes stick, some slide; the cap
// is sliding_onset_ratio times the overlap). Every lane touches, as in the pair kernel, which
// settles a candidate that is surely apart before the batch (the law is branchless anyway).
void fill(PairBatch& batch, double radius, double density, double sliding_onset_ratio, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  const double mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  batch.count = 0;
  for (int k = 0; k < PairBatch::kCapacity; ++k) {
    Vec3 normal(unit(random), unit(random), unit(random));
    normal.normalize();
    const double overlap = 1e-5 + 9e-5 * fraction(random);
    const Vec3 delta = (2.0 * radius - overlap) * normal;
    Vec3 history(unit(random), unit(random), unit(random));
    history -= history.dot(normal) * normal;
    history *= 1.3 * fraction(random) * sliding_onset_ratio * overlap / history.norm();
    batch.count = k + 1;
    batch.contact[k] = std::uint32_t(k);
    batch.body_i[k] = std::uint32_t(k), batch.body_j[k] = std::uint32_t(k + 1);
    batch.dx[k] = delta.x(), batch.dy[k] = delta.y(), batch.dz[k] = delta.z();
    batch.ri[k] = batch.rj[k] = radius;
    batch.mi[k] = batch.mj[k] = mass;
    batch.vx[k] = 1e-3 * unit(random), batch.vy[k] = 1e-3 * unit(random), batch.vz[k] = 1e-3 * unit(random);
    batch.wix[k] = 0.1 * unit(random), batch.wiy[k] = 0.1 * unit(random), batch.wiz[k] = 0.1 * unit(random);
    batch.wjx[k] = 0.1 * unit(random), batch.wjy[k] = 0.1 * unit(random), batch.wjz[k] = 0.1 * unit(random);
    batch.tx[k] = history.x(), batch.ty[k] = history.y(), batch.tz[k] = history.z();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the contact law's arithmetic in the L1 cache, and this core's roofs for its operations"};
  std::string scene_path = "data/scenes/zhou2001_base.toml";
  int repeats = 5;
  long batches = 200000, rounds = 2000000;
  app.add_option("--scene", scene_path,
                 "the particle-particle coefficients, time step, sphere size and density of this scene")
      ->capture_default_str();
  app.add_option("--repeats", repeats)->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--batches", batches, "batch evaluations per timing")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--rounds", rounds, "rounds of every chain per roof timing")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  sandpile::ContactParameters parameters;
  double time_step = 0.0, radius = 0.0, density = 0.0;
  try {
    const sandpile::Scene scene = sandpile::load_scene(scene_path);
    const std::vector<sandpile::ParticleSpec> particles = sandpile::initial_particles(scene);
    if (particles.empty()) throw std::runtime_error(scene_path + ": the scene has no spheres");
    parameters = sandpile::ContactParameters::from(scene.material, scene.particle_particle);
    time_step = sandpile::choose_time_step(scene, particles).time_step;
    radius = 0.5 * particles.front().diameter;
    density = scene.material.density;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }

  std::mt19937_64 random(1);
  PairBatch batch;
  fill(batch, radius, density, parameters.sliding_onset_ratio, random);
  const int lanes = batch.count;
  // evaluate() writes each lane's new d_t over the old: left alone, every history would grow
  // step by step to the sliding cap within a few hundred evaluations, and the timing would time
  // sliding contacts only. So each evaluation starts from the same histories, a mix of sticking
  // and sliding lanes; the copy back is timed on its own and taken off.
  const std::vector<double> tx(batch.tx, batch.tx + lanes), ty(batch.ty, batch.ty + lanes),
      tz(batch.tz, batch.tz + lanes);
  auto restore_histories = [&] {
    std::copy(tx.begin(), tx.end(), batch.tx);
    std::copy(ty.begin(), ty.end(), batch.ty);
    std::copy(tz.begin(), tz.end(), batch.tz);
  };
  const double evaluate_and_restore_seconds = median_seconds(repeats, [&] {
    for (long b = 0; b < batches; ++b) {
      restore_histories();
      batch.evaluate<true, true, true>(parameters, time_step);
      asm volatile("" : : "r"(&batch) : "memory");
    }
  });
  const double restore_seconds = median_seconds(repeats, [&] {
    for (long b = 0; b < batches; ++b) {
      restore_histories();
      asm volatile("" : : "r"(&batch) : "memory");
    }
  });
  const double law_seconds = evaluate_and_restore_seconds - restore_seconds;
  double check = 0.0;  // the forces must be finite, or the timing timed something else
  for (int k = 0; k < lanes; ++k) check += std::abs(batch.fnx[k]) + std::abs(batch.ftx[k]);
  if (!std::isfinite(check) || check == 0.0) {
    std::fprintf(stderr, "the batch's forces are %g: not a contact law's\n", check);
    return 1;
  }

  const Lanes a = Lanes{} + 0.999999, b = Lanes{} + 1e-7;
  const double multiply_add = ns_per_lane_in_registers(repeats, rounds, [a, b](Lanes x) { return x * a + b; });
  // 1.7 sqrt(x) tends to 2.89 and 1.000001 / x swings between two values: neither leaves the
  // normal range, nor settles on a round number.
  const long slow_rounds = std::max(1L, rounds / 4);
  const double square_root =
      ns_per_lane_in_simd_loop(repeats, slow_rounds, [](double x) { return std::sqrt(x) * kRootScale; });
  const double division = ns_per_lane_in_simd_loop(repeats, slow_rounds, [](double x) { return 1.000001 / x; });
  const double both = ns_per_lane_of_both(repeats, slow_rounds);

  std::printf("pair contact, kinematics and law, ns per contact: %.4g\n",
              law_seconds / (double(batches) * lanes) * 1e9);
  std::printf("multiply and add, flops per ns: %.4g\n", 2.0 / multiply_add);
  std::printf("square root, ns per lane: %.4g\n", square_root);
  std::printf("division, ns per lane: %.4g\n", division);
  std::printf("square root and division together, ns per lane: %.4g\n", both);
  return 0;
}
