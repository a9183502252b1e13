// Spheres poured in during a run ([insertion], and the poured_cone container that builds one):
// the plan's due times are the asked rate's exactly (by number and by mass); no sphere is placed
// overlapping another or a wall; a sphere that finds its region occupied waits for the next event
// and keeps the ids in order; a free sphere leaves at the stream's velocity and falls as theory
// says; the stream's flow through a plane below the region is the asked rate; the inserted count
// and mass are exact; a run continued from a mid-stream state repeats the uninterrupted one bit
// for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "sim/io/checkpoint.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/scene/poured_cone.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "tests/temp_files.hpp"

using namespace sandpile;
using sandpile::testing::temp_path;

namespace {

constexpr double kDensity = 2500.0, kDiameter = 0.01;

double mass_of(double d) { return kDensity * std::numbers::pi * d * d * d / 6.0; }

// A scene with a floor at z = 0 and a stream from a box well above it. `insertion` holds the
// [insertion] table's keys (region and velocity included).
std::string scene_text(const std::string& insertion, const std::string& particles = "diameter = 0.01\ncount = 0",
                       const std::string& gravity = "[0.0, 0.0, -9.81]") {
  return "[run]\nend_time = 2.0\n"
         "[material]\ndensity = 2500.0\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n"
         "[contact.particle_particle]\nsliding_friction = 0.4\nrolling_friction = 5.0e-5\ndamping = 0.4\n"
         "[contact.particle_wall]\nsliding_friction = 0.4\nrolling_friction = 5.0e-5\ndamping = 0.4\n"
         "[gravity]\nacceleration = " + gravity + "\n"
         "[particles]\n" + particles + "\n"
         "[[walls]]\ntype = \"plane\"\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n"
         "[insertion]\n" + insertion + "\n"
         "[output]\ninterval = 0.5\n";
}

const std::string kBoxStream =
    "region = { type = \"box\", min = [-0.05, -0.05, 0.5], max = [0.05, 0.05, 0.55] }\n"
    "velocity = [0.0, 0.0, -1.0]\n";

Simulation simulation_of(const Scene& scene) {
  const std::vector<ParticleSpec> start = initial_particles(scene);
  return Simulation(scene, start, choose_time_step(scene, start).time_step);
}

// The smallest gap between the surface of a sphere with an id of at least `first_new` and any other
// sphere's or the floor's (all spheres when first_new is 0).
double smallest_gap(const ParticleArrays& p, std::uint32_t first_new = 0) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] < first_new) continue;
    gap = std::min(gap, p.position[i].z() - p.radius[i]);
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j != i) gap = std::min(gap, (p.position[i] - p.position[j]).norm() - p.radius[i] - p.radius[j]);
    }
  }
  return gap;
}

// Parses `text` as `name`, which must be refused with a message holding every fragment.
void expect_refused(const std::string& text, const std::string& name, const std::vector<std::string>& fragments) {
  try {
    parse_scene(text, name);
    ADD_FAILURE() << name << " was accepted";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "no \"" << f << "\" in: " << m;
  }
}

}  // namespace

TEST(InsertionPlan, DueTimesFollowTheNumberRate) {
  const Scene s = parse_scene(scene_text(kBoxStream + "rate = 200.0\ncount = 50\nstart = 0.1\n"), "stream.toml");
  ASSERT_TRUE(s.insertion);
  const InsertionPlan& plan = s.insertion->plan;
  ASSERT_EQ(plan.size(), 50u);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    EXPECT_DOUBLE_EQ(plan.due[k], 0.1 + double(k) / 200.0);
    EXPECT_EQ(plan.diameters[k], kDiameter);
  }
  EXPECT_NEAR(plan.total_mass, 50 * mass_of(kDiameter), 1e-15);
  // The default interval: the 0.05 m the region spans along the stream, crossed at 1 m/s.
  EXPECT_NEAR(s.insertion->spec.every, 0.05, 1e-15);
  // Nothing comes to rest before the event that places the last sphere, due at 0.1 + 49 / 200 = 0.345 s:
  // events every 0.05 s from 0.1 s, so the one at 0.35 s.
  EXPECT_NEAR(s.rest_check_not_before, 0.35, 1e-12);
}

TEST(InsertionPlan, UntilEndsTheStreamAndAMassRateDeliversItsMassOnTime) {
  // 200 spheres/s from 0 until 0.5 s: spheres 0 .. 99 are due before 0.5 s.
  const Scene counted = parse_scene(scene_text(kBoxStream + "rate = 200.0\nuntil = 0.5\n"), "until.toml");
  EXPECT_EQ(counted.insertion->plan.size(), 100u);
  // By mass, with sizes: sphere k is due when the spheres before it have been delivered at the rate.
  const std::string sizes = "count = 0\nsize_distribution = { law = \"lognormal\", d50 = 0.01, sigma = 0.2, by = \"mass\" }";
  const Scene s = parse_scene(scene_text(kBoxStream + "mass_rate = 0.2\nuntil = 1.0\n", sizes), "mass.toml");
  const InsertionPlan& plan = s.insertion->plan;
  ASSERT_GT(plan.size(), 100u);
  double before = 0.0;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    EXPECT_NEAR(plan.due[k], before / 0.2, 1e-12);
    EXPECT_GE(plan.diameters[k], 0.01 * std::exp(-3 * 0.2) * (1 - 1e-12));
    EXPECT_LE(plan.diameters[k], 0.01 * std::exp(3 * 0.2) * (1 + 1e-12));
    before += mass_of(plan.diameters[k]);
  }
  // The last sphere is due before until, and the mass delivered by then reaches the rate's 0.2 kg.
  EXPECT_LT(plan.due.back(), 1.0);
  EXPECT_GE(before, 0.2 * 1.0);
  EXPECT_LT(before - mass_of(plan.diameters.back()), 0.2 * 1.0);
  EXPECT_NEAR(plan.total_mass, before, 1e-15);
}

TEST(InsertionPlan, TheSameSeedGivesTheSameSizesAndTheFillIsUntouched) {
  const std::string sizes = "count = 20\nregion_min = [-0.1, -0.1, 0.05]\nregion_max = [0.1, 0.1, 0.2]\n"
                            "size_distribution = { law = \"uniform\", min = 0.008, max = 0.012 }";
  const Scene a = parse_scene(scene_text(kBoxStream + "rate = 100.0\ncount = 30\n", sizes), "a.toml");
  const Scene b = parse_scene(scene_text(kBoxStream + "rate = 100.0\ncount = 30\n", sizes), "b.toml");
  EXPECT_EQ(a.insertion->plan.diameters, b.insertion->plan.diameters);
  // The fill draws from its own stream: the same with an insertion as without one.
  std::string without = scene_text(kBoxStream + "rate = 100.0\ncount = 30\n", sizes);
  without.erase(without.find("[insertion]"), without.find("[output]") - without.find("[insertion]"));
  const auto with_fill = initial_particles(a), without_fill = initial_particles(parse_scene(without, "c.toml"));
  ASSERT_EQ(with_fill.size(), without_fill.size());
  for (std::size_t k = 0; k < with_fill.size(); ++k) {
    EXPECT_EQ(with_fill[k].position, without_fill[k].position);
    EXPECT_EQ(with_fill[k].diameter, without_fill[k].diameter);
  }
}

TEST(Insertion, NoSphereIsPlacedOverlappingAnotherOrAWallAndTheCountAndMassAreExact) {
  // 400 spheres/s into a box 1.2 d deep: every 0.012 s (its depth at 1 m/s) a batch of about 5, with
  // the last batch's spheres still near the region.
  const std::string stream = "region = { type = \"box\", min = [-0.03, -0.03, 0.2], max = [0.03, 0.03, 0.212] }\n"
                             "velocity = [0.0, 0.0, -1.0]\nrate = 400.0\ncount = 120\n";
  const Scene scene = parse_scene(scene_text(stream), "dense.toml");
  Simulation sim = simulation_of(scene);
  EXPECT_EQ(sim.id_count(), 120u);
  std::size_t seen = 0;
  double smallest = std::numeric_limits<double>::infinity();
  while (sim.time() < 0.4) {
    sim.advance();
    if (sim.particles().size() != seen) {
      // A step that inserted: its new spheres (the ids from `seen` on) touch nothing yet.
      smallest = std::min(smallest, smallest_gap(sim.particles(), std::uint32_t(seen)));
      seen = sim.particles().size();
    }
  }
  EXPECT_GE(smallest, 0.0);
  ASSERT_NE(sim.inserter(), nullptr);
  EXPECT_EQ(sim.inserter()->inserted(), 120u);
  EXPECT_EQ(sim.particles().size(), 120u);
  EXPECT_NEAR(sim.inserter()->inserted_mass(), 120 * mass_of(kDiameter), 1e-15);
  // Ids are the plan's, from 0 (no sphere at the start).
  std::vector<std::uint32_t> ids(sim.particles().id.begin(), sim.particles().id.end());
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 0; k < ids.size(); ++k) EXPECT_EQ(ids[k], k);
}

TEST(Insertion, AFreeSphereLeavesAtTheStreamsVelocityAndFallsAsTheoryHas) {
  const std::string stream = "region = { type = \"cylinder\", base_centre = [0.0, 0.0, 0.5], radius = 0.006, height = 0.012 }\n"
                             "velocity = [0.3, 0.0, -0.5]\nrate = 10.0\ncount = 1\nstart = 0.05\nevery = 0.01\n";
  const Scene scene = parse_scene(scene_text(stream), "one.toml");
  Simulation sim = simulation_of(scene);
  while (sim.particles().size() == 0) sim.advance();
  // Inserted at the first step end at or after 0.05 s, at the stream's velocity.
  const double t0 = sim.time();
  EXPECT_GE(t0, 0.05);
  EXPECT_LT(t0, 0.05 + sim.time_step() * 1.5);
  const Vec3 x0 = sim.particles().position[0];
  EXPECT_NEAR((sim.particles().velocity[0] - Vec3(0.3, 0.0, -0.5)).norm(), 0.0, 1e-12);
  // A sphere of radius 0.005 in a region of radius 0.006 and height 0.012: its centre within 0.001
  // of the axis and 0.001 of the middle height.
  EXPECT_LE(std::hypot(x0.x(), x0.y()), 0.001 + 1e-15);
  EXPECT_NEAR(x0.z(), 0.506, 0.001 + 1e-15);
  // Velocity Verlet is exact under a constant force: x0 + v0 t + g t^2 / 2.
  while (sim.time() < t0 + 0.2) sim.advance();
  const double t = sim.time() - t0;
  const Vec3 expected = x0 + Vec3(0.3, 0.0, -0.5) * t + 0.5 * Vec3(0, 0, -9.81) * t * t;
  EXPECT_NEAR((sim.particles().position[0] - expected).norm(), 0.0, 1e-9);
}

TEST(Insertion, ASphereWhoseRegionIsOccupiedWaitsForTheNextEvent) {
  // A listed sphere sits in the middle of a region 1.5 d wide (centres within +-0.0025 m across, 0.005 m
  // deep) and drifts out along x at 0.1 m/s without gravity. The farthest centre a new sphere may have,
  // (-0.0025, +-0.0025, 0.0025 off its height), is clear of it once 0.1 t + 0.0025 >= sqrt(1e-4 - 2 (0.0025)^2),
  // at t = 0.0685 s: events every 0.02 s try at 0, 0.02, 0.04, 0.06 (all refused) and place it at 0.08 s.
  const std::string stream = "region = { type = \"box\", min = [-0.0075, -0.0075, 0.1], max = [0.0075, 0.0075, 0.115] }\n"
                             "velocity = [0.0, 0.0, 0.0]\nrate = 1000.0\ncount = 1\nevery = 0.02\n";
  const std::string listed = "diameter = 0.01\ncount = 0\n[[particles.list]]\nposition = [0.0, 0.0, 0.1075]\n"
                             "diameter = 0.01\nvelocity = [0.1, 0.0, 0.0]";
  const Scene scene = parse_scene(scene_text(stream, listed, "[0.0, 0.0, 0.0]"), "blocked.toml");
  Simulation sim = simulation_of(scene);
  EXPECT_EQ(sim.id_count(), 2u);
  while (sim.time() < 0.079) {
    sim.advance();
    ASSERT_EQ(sim.particles().size(), 1u) << "t = " << sim.time();
  }
  while (sim.time() < 0.081) sim.advance();
  ASSERT_EQ(sim.particles().size(), 2u);
  EXPECT_EQ(sim.inserter()->inserted(), 1u);
  EXPECT_GE(smallest_gap(sim.particles()), 0.0);
  const auto& ids = sim.particles().id;
  EXPECT_NE(std::find(ids.begin(), ids.end(), 1u), ids.end());  // the stream's first id follows the listed sphere's
}

TEST(Insertion, TheStreamCrossesAPlaneBelowAtTheAskedRate) {
  // 300 spheres/s for 2 s fall from 0.5 m through z = 0.3, side by side at one velocity (they never
  // meet). Each crosses a fall time after its batch was placed, spread by the region's depth, so over
  // the steady second [0.6, 1.6) s the crossings count the asked 300 to within the batch (15 spheres)
  // that each end of the window may split.
  const Scene scene = parse_scene(scene_text(kBoxStream + "rate = 300.0\nuntil = 2.0\n"), "flow.toml");
  Simulation sim = simulation_of(scene);
  const double plane = 0.3;
  std::vector<bool> crossed(sim.id_count(), false);
  std::size_t in_window = 0;
  while (sim.time() < 1.6) {
    sim.advance();
    const ParticleArrays& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (crossed[p.id[i]] || p.position[i].z() > plane) continue;
      crossed[p.id[i]] = true;
      if (sim.time() >= 0.6) ++in_window;
    }
  }
  const double batch = 300.0 * scene.insertion->spec.every;
  EXPECT_NEAR(double(in_window), 300.0, batch);
  EXPECT_EQ(scene.insertion->plan.size(), 600u);
}

TEST(Insertion, AStateTakenMidStreamContinuesBitForBitThroughACheckpointFile) {
  // Listed spheres first (ids 0 and 1) and a stream after them, so the stream's ids (from 2) differ
  // from the number of spheres present when the state is taken.
  const std::string stream = "region = { type = \"box\", min = [-0.03, -0.03, 0.1], max = [0.03, 0.03, 0.12] }\n"
                             "velocity = [0.0, 0.0, -0.5]\nrate = 300.0\ncount = 60\n";
  const std::string listed = "diameter = 0.01\ncount = 0\n[[particles.list]]\nposition = [0.05, 0.0, 0.005]\ndiameter = 0.01\n"
                             "[[particles.list]]\nposition = [-0.05, 0.0, 0.005]\ndiameter = 0.01";
  const Scene scene = parse_scene(scene_text(stream, listed), "resume.toml");
  Simulation whole = simulation_of(scene);
  while (whole.time() < 0.08) whole.advance();
  // Through a file, and into a Simulation built from the saved spheres, as `sandpile run --resume` does.
  const auto file = temp_path("insertion-checkpoint.h5");
  write_checkpoint(file, Checkpoint{scene.source_text, scene.source_path, whole.export_state(), {}});
  const SimulationState mid = read_checkpoint(file).simulation;
  EXPECT_GT(mid.insertion.inserted, 0u);
  EXPECT_LT(mid.insertion.inserted, 60u);
  EXPECT_EQ(mid.insertion.inserted, whole.inserter()->inserted());
  EXPECT_EQ(mid.insertion.last_event, whole.inserter()->progress().last_event);
  EXPECT_EQ(mid.initial_count, 2u);
  std::vector<ParticleSpec> saved;
  for (std::size_t i = 0; i < mid.particles.size(); ++i) {
    saved.push_back(ParticleSpec{mid.particles.position[i], mid.particles.velocity[i], mid.particles.angular_velocity[i],
                                 2.0 * mid.particles.radius[i]});
  }
  Simulation resumed(scene, saved, whole.time_step());
  resumed.import_state(mid);
  EXPECT_EQ(resumed.id_count(), 62u);
  for (int k = 0; k < 4000; ++k) {
    whole.advance();
    resumed.advance();
  }
  ASSERT_EQ(whole.particles().size(), resumed.particles().size());
  EXPECT_EQ(whole.inserter()->inserted(), 60u);
  EXPECT_EQ(resumed.inserter()->inserted(), 60u);
  for (std::size_t i = 0; i < whole.particles().size(); ++i) {
    ASSERT_EQ(whole.particles().id[i], resumed.particles().id[i]);
    ASSERT_EQ(whole.particles().position[i], resumed.particles().position[i]);
    ASSERT_EQ(whole.particles().velocity[i], resumed.particles().velocity[i]);
  }
  // A state with more inserted than the stream holds, or than were due by its last event, belongs
  // to another scene.
  for (const auto& [inserted, last_event] : {std::pair<std::uint64_t, std::int64_t>{61, mid.insertion.last_event},
                                             {mid.insertion.inserted + 20, mid.insertion.last_event},
                                             {mid.insertion.inserted, -1}}) {
    SimulationState wrong = mid;
    wrong.insertion.inserted = inserted;
    wrong.insertion.last_event = last_event;
    Simulation other = simulation_of(scene);
    EXPECT_THROW(other.import_state(wrong), std::runtime_error) << inserted << " " << last_event;
  }
}

TEST(Insertion, AWallThroughTheRegionKeepsItsSpheresOnItsSide) {
  // The floor (z = 0) cuts the region, which reaches 2 cm below it, and a tube (a thin shell of radius
  // 0.025 about the z axis) runs through it: no sphere may be placed behind the floor, nor touching
  // either wall. Without gravity the spheres stay where they were placed.
  const std::string stream = "region = { type = \"box\", min = [-0.04, -0.04, -0.02], max = [0.04, 0.04, 0.03] }\n"
                             "velocity = [0.0, 0.0, 0.0]\nrate = 2000.0\ncount = 20\nevery = 0.01\n";
  std::string text = scene_text(stream, "diameter = 0.01\ncount = 0", "[0.0, 0.0, 0.0]");
  text.replace(text.find("[insertion]"), 11,
               "[[walls]]\ntype = \"cylinder\"\nname = \"tube\"\nbase_centre = [0.0, 0.0, -0.05]\naxis = [0.0, 0.0, 1.0]\n"
               "radius = 0.025\nlength = 0.1\nside = \"both\"\n[insertion]");
  const Scene scene = parse_scene(text, "walls.toml");
  Simulation sim = simulation_of(scene);
  while (sim.time() < 0.02) sim.advance();
  const ParticleArrays& p = sim.particles();
  ASSERT_EQ(p.size(), 20u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.position[i].z(), kDiameter / 2) << i;  // in front of the floor, not touching it
    EXPECT_GE(std::abs(std::hypot(p.position[i].x(), p.position[i].y()) - 0.025), kDiameter / 2) << i;
  }
}

TEST(InsertionScene, AThinRegionIsRefusedWhereItsBatchCannotBePlaced) {
  // A box 6 x 6 d and 1.2 d deep: centres within a 5 x 5 d slab 0.2 d deep, where spheres place as
  // discs in a plane. Random sequential addition of discs jams at 0.547 of the plane (Feder 1980):
  // at most about 0.547 x 25 / (pi / 4) = 17 spheres. 24 per event fill 0.29 of the box, below the
  // volume bound, but cannot be placed.
  const std::string thin = "region = { type = \"box\", min = [-0.03, -0.03, 0.2], max = [0.03, 0.03, 0.212] }\n"
                           "velocity = [0.0, 0.0, -1.0]\nrate = 2000.0\ncount = 100\n";
  expect_refused(scene_text(thin), "thin.toml", {"[insertion] rate", "could be placed in the empty region"});
  // The same region at a quarter of the rate (6 per event) is accepted.
  const std::string sparse = "region = { type = \"box\", min = [-0.03, -0.03, 0.2], max = [0.03, 0.03, 0.212] }\n"
                             "velocity = [0.0, 0.0, -1.0]\nrate = 500.0\ncount = 100\n";
  EXPECT_NO_THROW(parse_scene(scene_text(sparse), "sparse.toml"));
}

TEST(PouredCone, ContainerBuildsTheBaseTheSinkAndAStreamFromTheOutlet) {
  const std::string text =
      "[run]\nend_time = 3.0\n"
      "[material]\ndensity = 2500.0\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n"
      "[contact.particle_particle]\nsliding_friction = 0.4\nrolling_friction = 5.0e-5\ndamping = 0.4\n"
      "[contact.particle_wall]\nsliding_friction = 0.4\nrolling_friction = 5.0e-5\ndamping = 0.4\n"
      "[gravity]\nacceleration = [0.0, 0.0, -9.81]\n"
      "[particles]\ndiameter = 0.01\ncount = 500\n"
      "[container]\nkind = \"poured_cone\"\nbase_diameter = 20\ndrop_height = 30\noutlet_diameter = 6\n"
      "outlet_speed = 0.5\npour_rate = 400\n"
      "[output]\ninterval = 0.5\n";
  const Scene s = parse_scene(text, "cone.toml");
  ASSERT_TRUE(s.insertion);
  EXPECT_EQ(s.fill->count, 0u);  // poured, not filled
  EXPECT_EQ(s.insertion->plan.size(), 500u);
  const InsertionRegion& r = s.insertion->spec.region;
  EXPECT_EQ(r.shape, InsertionRegion::Shape::cylinder);
  EXPECT_DOUBLE_EQ(r.base_centre.z(), 0.30);
  EXPECT_DOUBLE_EQ(r.radius, 0.03);
  EXPECT_DOUBLE_EQ(r.height, kOutletRegionLength * 0.01);
  EXPECT_TRUE(s.insertion->spec.velocity.isApprox(Vec3(0, 0, -0.5)));
  // One event per region length at the outlet speed.
  EXPECT_NEAR(s.insertion->spec.every, 0.02 / 0.5, 1e-15);
  ASSERT_TRUE(s.heap_base);
  EXPECT_DOUBLE_EQ(s.heap_base->radius, 0.10);
  ASSERT_TRUE(s.sink_below_height);
  EXPECT_DOUBLE_EQ(*s.sink_below_height, -0.05);
  // The at-rest stop waits for the event that places the last sphere, due at 499 / 400 s: events
  // every 0.04 s, so the one at 1.28 s.
  EXPECT_NEAR(s.rest_check_not_before, 1.28, 1e-12);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].shape, WallShape::disc);
  // The time step counts the fall from the outlet's top to the base (0.32 m) at the outlet speed.
  const TimeStepChoice dt = choose_time_step(s, initial_particles(s));
  EXPECT_NEAR(dt.impact_speed, 2.0 * std::sqrt(0.5 * 0.5 + 2 * 9.81 * 0.32), 1e-9);
}

TEST(InsertionScene, AStreamItsRegionCannotHoldIsRefusedWithTheKey) {
  // 4000 spheres/s at 1 m/s through a box 6 cm square and 1.2 cm deep: 48 spheres per 0.012 s event,
  // 2.5e-5 m^3 of spheres in 4.32e-5 m^3, 0.58 of the region's volume.
  const std::string crowded = "region = { type = \"box\", min = [-0.03, -0.03, 0.2], max = [0.03, 0.03, 0.212] }\n"
                              "velocity = [0.0, 0.0, -1.0]\nrate = 4000.0\ncount = 100\n";
  expect_refused(scene_text(crowded), "crowded.toml", {"crowded.toml", "[insertion] rate", "48 spheres", "0.58"});
}
