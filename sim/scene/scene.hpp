#pragma once
// A validated scene in SI units: what scene_parser produces and Simulation consumes.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/insertion.hpp"
#include "sim/scene/material.hpp"
#include "sim/scene/size_distribution.hpp"
#include "sim/physics/vector.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

struct ParticleSpec {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  double diameter = 0.0;
};

// Spheres placed at random, without overlap, inside an axis-aligned box (their whole body inside).
// A fill region's round side: centres of spheres of the scene's d stay within `radius` of the
// axis through `point` (the inside of a tube). The fill's box bounds it.
struct FillCylinder {
  Vec3 point = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // unit
  double radius = 0.0;        // m, for the centres of spheres of the scene's d
  // `narrower`: how much closer to the axis a sphere's centre must stay than a d sphere's.
  bool holds(const Vec3& x, double narrower) const {
    const Vec3 offset = x - point;
    return (offset - offset.dot(axis) * axis).norm() <= radius - narrower;
  }
};

struct RandomFill {
  std::size_t count = 0;
  // The scene's d: the one diameter, or with a size distribution its d50 (stated_diameter()).
  double diameter = 0.0;
  // Where the centres of spheres of `diameter` may go. A sphere of another size keeps the same
  // clearance from every side: its centre's box is narrower by the difference of the radii.
  Vec3 region_min = Vec3::Zero(), region_max = Vec3::Zero();
  std::optional<SizeDistributionSpec> size_distribution;  // empty: every sphere has `diameter`
  std::optional<FillCylinder> within_cylinder;            // empty: the whole box
};

// The middle plate of the discharge container: "above the plate" means z above its top face
// and x within its extent.
struct HeapRegion {
  double plate_top = 0.0;
  double x_min = 0.0, x_max = 0.0;
  bool contains(const Vec3& x) const { return x.z() > plate_top && x.x() >= x_min && x.x() <= x_max; }
};

// Where a heap round a vertical axis stands (the lifted cylinder, the poured cone): the axis
// crosses the base at (x, y); the base's top is at z = top; a disc base has a radius, a floor
// without edge an infinite one.
struct HeapBase {
  double x = 0.0, y = 0.0, top = 0.0;
  double radius = std::numeric_limits<double>::infinity();
};

// The rotating drum: axis along +y from the origin, turning right-handed about it at `spin`
// (rad/s) at full speed from steady_from on.
struct DrumGeometry {
  double radius = 0.0, length = 0.0;  // m
  double spin = 0.0;                  // rad/s
  double steady_from = 0.0;           // s, when it reaches full speed
};

// `[particles] from = "file"`: the initial state comes from a LIGGGHTS/LAMMPS dump frame or a
// LAMMPS data file. The scene only names it; the file is read outside sim/ (see
// analysis/formats/particle_import.hpp) so one reader per format serves both import and analysis.
struct ParticleImport {
  std::string path;  // resolved against the scene file's folder
  long frame = -1;   // dump frame index, negative from the end
};

// Explicit spheres that start overlapping each other or a wall (sim/scene/initial_geometry.hpp).
struct StartOptions {
  double tolerated_overlap = 0.05;  // fraction of the smaller radius accepted as a resting contact
  bool separate_overlaps = false;   // push overlapping spheres apart (positions only) instead of refusing
};

// The run guard (sim/run_guard.hpp): stops the run at once on NaN, a deep overlap or a fast sphere.
struct GuardOptions {
  double max_overlap = 0.3;              // fraction of the smaller radius of the contact
  std::optional<double> max_speed;       // m/s; empty: five times the time step's impact speed
  std::uint64_t check_every = 10;        // steps (and before every frame)
};

struct Scene {
  std::string source_path;
  std::string source_text;

  double end_time = 0.0;
  std::optional<double> time_step;      // empty: chosen from the Rayleigh and Hertz times
  double time_step_fraction = 0.1;
  std::optional<double> max_impact_speed;  // for the Hertz contact time; empty: from the scene
  std::uint64_t seed = 1;
  double neighbor_skin = 0.0;           // metres
  double neighbor_skin_diameters = 0.3; // the same in units of the largest diameter, as given

  Material material;
  ContactCoefficients particle_particle, particle_wall;
  Vec3 gravity = Vec3::Zero();

  std::vector<Wall> walls;
  std::vector<ParticleSpec> particles;  // listed explicitly
  std::optional<RandomFill> fill;       // generated at start
  std::optional<ParticleImport> particles_from;  // read into `particles` before the run
  std::optional<Insertion> insertion;   // spheres poured in during the run, after those above
  std::optional<HeapRegion> heap_region;
  std::optional<HeapBase> heap_base;
  std::optional<DrumGeometry> drum;
  std::optional<double> sink_below_height;  // particles whose centre falls below are removed

  // Stop when every particle above the plate (every particle, without a plate) has been slower
  // than at_rest_speed for at_rest_duration, checked from rest_check_from on. 0 disables it.
  double at_rest_speed = 0.0;
  double at_rest_duration = 0.05;
  double rest_check_from = 0.0;
  double rest_check_not_before = 0.0;  // a container's floor under it (the lifted cylinder's removal)

  double output_interval = 0.0;         // seconds between snapshots
  double observables_interval = 0.0;    // seconds between observable samples
  bool output_contacts = true;
  std::optional<double> checkpoint_interval;  // s between checkpoints; default: output_interval

  StartOptions start;
  GuardOptions guard;

  std::vector<std::string> warnings;    // accepted but worth telling (e.g. nu >= 0.5)

  // The largest sphere the scene can hold: listed ones, the fill's and the insertion's, whose
  // largest is the size distribution's upper truncation (known before any size is drawn).
  double largest_diameter() const;
};

}  // namespace sandpile
