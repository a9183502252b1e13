// The same scene, seed and thread count give bit-identical states; because every particle sums
// its own contacts in a fixed order, so do different thread counts.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>

#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"

using namespace sandpile;

namespace {

// The 2000-sphere reference container (large enough for every loop to run in parallel); by
// 0.23 s the lower part of the fill has landed on the plate and is colliding.
std::vector<double> state_after(int threads, int steps) {
  omp_set_num_threads(threads);
  const Scene scene = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_base.toml");
  Simulation sim(scene, initial_particles(scene), 4e-5);
  for (int k = 0; k < steps; ++k) sim.advance();
  // Ordered by id: rows are an implementation detail.
  std::vector<double> out(6 * sim.initial_count(), 0.0);
  const ParticleArrays& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out[6 * p.id[i] + k] = p.position[i][k];
      out[6 * p.id[i] + 3 + k] = p.angular_velocity[i][k];
    }
  }
  return out;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Determinism, SameSeedSameThreadsIsBitIdentical) {
  EXPECT_TRUE(bit_identical(state_after(2, 5000), state_after(2, 5000)));
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
  const auto one = state_after(1, 5000), two = state_after(2, 5000);
  EXPECT_TRUE(bit_identical(one, two));
}
