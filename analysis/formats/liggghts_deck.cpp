#include "analysis/formats/liggghts_deck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "analysis/formats/deck_geometry.hpp"
#include "analysis/formats/lammps_data_file.hpp"

namespace sandpile {
namespace {

// An ASCII STL of an axis-aligned rectangle: two triangles whose normal is `normal_axis` times
// `sign`, at `level` along it, spanning [lo, hi] in the other two axes.
void write_rectangle_stl(const std::filesystem::path& file, const std::string& name, int normal_axis, double sign,
                         double level, const Vec3& lo, const Vec3& hi) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out.precision(17);
  const int a = (normal_axis + 1) % 3, b = (normal_axis + 2) % 3;  // a x b is +normal_axis
  auto corner = [&](double u, double v) {
    Vec3 p = Vec3::Zero();
    p[normal_axis] = level;
    p[a] = u;
    p[b] = v;
    return p;
  };
  Vec3 normal = Vec3::Zero();
  normal[normal_axis] = sign;
  // Counter-clockwise seen from the side the normal points to.
  std::vector<Vec3> quad{corner(lo[a], lo[b]), corner(hi[a], lo[b]), corner(hi[a], hi[b]), corner(lo[a], hi[b])};
  if (sign < 0) std::swap(quad[1], quad[3]);
  out << "solid " << name << "\n";
  for (const auto& triangle : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    out << "  facet normal " << normal.x() << " " << normal.y() << " " << normal.z() << "\n    outer loop\n";
    for (int k : triangle) out << "      vertex " << quad[k].x() << " " << quad[k].y() << " " << quad[k].z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

// The smallest coefficientRestitution LIGGGHTS 3.8 takes (it requires 0.05 < e <= 1), and the
// damping c it stands for: the largest a deck can write.
constexpr double kLowestRestitution = 0.05;
double largest_damping() {
  const double log_e = std::log(kLowestRestitution);
  return std::sqrt(10.0 / 9.0) * std::abs(log_e) / std::hypot(log_e, std::numbers::pi);
}

// The sink's extent across the vertical. Sandpile's sink has no edge; this one spans, along each
// horizontal axis, the two planes that face each other across it for the whole run (the side
// walls: no sphere gets past them), or else ten times the initial box's size beyond that box, for
// spheres that spread where no wall stops them. A sink no wider than it must be matters: each
// step LIGGGHTS checks the spheres near the sink's triangles, and a sink ten boxes wide made its
// run of the base scene markedly slower than one that spans the side walls.
std::pair<Vec3, Vec3> sink_extent(const Scene& scene, const DeckStart& start) {
  const double margin = start.smallest_diameter;
  const Vec3 reach = 10.0 * (start.box.hi - start.box.lo) + Vec3::Constant(margin);
  Vec3 lo = start.box.lo - reach, hi = start.box.hi + reach;
  for (int a : {0, 1}) {
    std::optional<double> floor, ceiling;  // the innermost planes facing +a and -a
    for (const Wall& w : scene.walls) {
      if (w.shape != WallShape::plane || axis_of(w.normal) != a || w.removed_at < scene.end_time) continue;
      if (w.normal[a] > 0) floor = std::max(floor.value_or(-1e300), w.point[a]);
      else ceiling = std::min(ceiling.value_or(1e300), w.point[a]);
    }
    if (floor && ceiling && *floor < *ceiling) lo[a] = *floor - margin, hi[a] = *ceiling + margin;
  }
  return {lo, hi};
}

}  // namespace

void check_liggghts_deck(const Scene& scene) {
  const std::string& file = scene.source_path;
  for (const NamedPairing& pairing : named_pairings(scene)) {
    const ContactCoefficients* c = pairing.coefficients;
    if (c->epsd_rolling && c->rolling_friction > 0.0) {
      throw std::runtime_error(file + ": [contact] rolling_model = \"" + (c->rolling_torsion ? "epsd_torsion" : "epsd") +
                               "\": the LIGGGHTS deck writes only the constant rolling torque (rolling_friction cdt); "
                               "export --lammps-input writes a spring");
    }
    if (!(c->damping >= 0.0 && c->damping < largest_damping())) {
      throw std::runtime_error(damping_key(scene, pairing) + ": LIGGGHTS cannot express it (its coefficientRestitution must be above " +
                               deck_number(kLowestRestitution) + ", which is c below " + deck_number(largest_damping()) + ")");
    }
  }
  const double nu = scene.material.poisson_ratio;
  if (!(nu >= 0.0 && nu <= 0.5)) {
    throw std::runtime_error(file + ": [material] poisson_ratio = " + deck_number(nu) +
                             ": LIGGGHTS takes a poissonsRatio in [0, 0.5] only");
  }
  refuse_what_decks_cannot_hold(scene, "LIGGGHTS");
}

double liggghts_restitution_for(double damping) {
  const double beta = damping / std::sqrt(10.0 / 9.0);
  if (!(damping >= 0.0 && damping < largest_damping())) {
    throw std::runtime_error("a damping of c = " + deck_number(damping) + " is beyond LIGGGHTS 3.8: its coefficientRestitution "
                             "must be above " + deck_number(kLowestRestitution) + ", which is c below " +
                             deck_number(largest_damping()));
  }
  if (damping == 0.0) return 1.0;
  return std::exp(-std::numbers::pi * beta / std::sqrt(1.0 - beta * beta));
}

LiggghtsDeck write_liggghts_deck(const Scene& scene, const std::filesystem::path& dir) {
  check_liggghts_deck(scene);  // before any file is written, so a refused scene leaves none behind
  const DeckStart start = deck_start(scene);
  const double smallest = start.smallest_diameter, time_step = start.time_step;
  const std::vector<DeckPhase> phases = deck_phases(scene, time_step);
  LiggghtsDeck deck;
  deck.input = dir / "in.liggghts";
  deck.data = dir / "data.initial.liggghts";
  {
    std::ofstream data(deck.data);
    if (!data) throw std::runtime_error(deck.data.string() + ": cannot write");
    // Two atom types: the spheres are type 1, every wall type 2 (the second material).
    write_lammps_data(data, start.spheres, scene.material.density, start.box,
                      "LIGGGHTS data file (atom_style granular): the initial spheres of " + scene.source_path +
                          " (sandpile id + 1)",
                      2);
  }
  const auto& pp = scene.particle_particle;
  const auto& pw = scene.particle_wall;
  const double e_pp = liggghts_restitution_for(pp.damping), e_pw = liggghts_restitution_for(pw.damping);
  // cdt's torque is coefficientRollingFriction x R* x F_n; ours is mu_r F_cn, so the coefficient is
  // mu_r / R*, for two of the smallest spheres (R* = r / 2) and one against a wall (R* = r).
  const double r = 0.5 * smallest;
  const bool rolling = pp.rolling_friction > 0.0 || pw.rolling_friction > 0.0;
  const std::string model =
      std::string("model hertz tangential history") + (rolling ? " rolling_friction cdt" : "");
  auto table = [](double particle, double wall) {
    return deck_number(particle) + " " + deck_number(wall) + " " + deck_number(wall) + " " + deck_number(wall);
  };
  const double E = scene.material.youngs_modulus, nu = scene.material.poisson_ratio;
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(scene.output_interval / time_step));

  std::ofstream in(deck.input);
  if (!in) throw std::runtime_error(deck.input.string() + ": cannot write");
  in << "# LIGGGHTS deck of " << scene.source_path << ", written by `sandpile export --liggghts-input`.\n"
     << "# Run: mpirun -np 4 liggghts -in in.liggghts. How its contact model differs from sandpile's:\n"
     << "# docs/MODEL.md, \"Model differences in the LIGGGHTS deck\". Tested with LIGGGHTS 3.8.0.\n"
     << "atom_style granular\natom_modify map array\nboundary m m m\nnewton off\ncommunicate single vel yes\nunits si\n"
     // LIGGGHTS refuses a Young's modulus below 5e6 Pa without it (the paper's is 2.16e6).
     << "soft_particles yes\n"
     << "read_data " << deck.data.filename().string() << "\n"
     << "neighbor " << deck_number(scene.neighbor_skin) << " bin\nneigh_modify delay 0\n"
     << "fix m1 all property/global youngsModulus peratomtype " << deck_number(E) << " " << deck_number(E) << "\n"
     << "fix m2 all property/global poissonsRatio peratomtype " << deck_number(nu) << " " << deck_number(nu) << "\n"
     << "fix m3 all property/global coefficientRestitution peratomtypepair 2 " << table(e_pp, e_pw) << "\n"
     << "fix m4 all property/global coefficientFriction peratomtypepair 2 "
     << table(pp.sliding_friction, pw.sliding_friction) << "\n";
  if (rolling) {
    in << "fix m5 all property/global coefficientRollingFriction peratomtypepair 2 "
       << table(pp.rolling_friction / (0.5 * r), pw.rolling_friction / r) << "\n";
  }
  in << "pair_style gran " << model << " limitForce on\npair_coeff * *\n"
     << "timestep " << deck_number(time_step) << "\n"
     << "fix integrate all nve/sphere\n";
  if (scene.gravity.norm() > 0.0) {
    const Vec3 g = scene.gravity.normalized();
    in << "fix gravity all gravity " << deck_number(scene.gravity.norm()) << " vector " << deck_number(g.x()) << " "
       << deck_number(g.y()) << " " << deck_number(g.z()) << "\n";
  }
  const std::string wall_fix = "wall/gran " + model;
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const Wall& w = scene.walls[k];
    if (w.shape != WallShape::plane || !stands_at_start(w)) continue;
    const int a = axis_of(w.normal);  // axis-aligned: check_liggghts_deck() checked
    in << "fix wall_" << k << " all " << wall_fix << " primitive type 2 " << kDeckAxis[a] << "plane " << deck_number(w.point[a])
       << " limitForce on  # " << w.name << "\n";
  }
  if (scene.sink_below_height) {
    // A sphere whose centre crosses the sink plane going down is deleted (sandpile drops it at
    // its next neighbour-list rebuild).
    const std::filesystem::path sink = dir / "sink.stl";
    const auto [lo, hi] = sink_extent(scene, start);
    write_rectangle_stl(sink, "sink", 2, -1.0, *scene.sink_below_height, lo, hi);
    deck.meshes.push_back(sink);
    in << "fix sink_mesh all mesh/surface file " << sink.filename().string() << " type 2\n"
       << "fix sink all massflow/mesh mesh sink_mesh vec_side 0 0 -1 count once delete_atoms yes\n";
  }
  in << "compute pairs all pair/gran/local pos id force_normal force_tangential\n"
     << "dump particles all custom " << every << " particles.*.liggghts id type x y z vx vy vz omegax omegay omegaz radius\n"
     << "dump pairs all local " << every << " pairs.*.local";
  // pos: 6 columns, id: 3 (two ids and a periodic flag), force_normal and force_tangential: 3 each.
  for (int k = 1; k <= 15; ++k) in << " c_pairs[" << k << "]";
  in << "\nthermo " << every << "\nthermo_style custom step atoms ke\n";

  for (std::size_t phase = 0; phase < phases.size(); ++phase) {
    const std::string plates = "plates_" + std::to_string(phase);
    if (phase > 0 && !phases[phase - 1].plates.empty()) {
      in << "unfix plates_" << phase - 1 << "\n";
      for (std::size_t p = 0; p < phases[phase - 1].plates.size(); ++p) in << "unfix plate_" << phase - 1 << "_" << p << "\n";
    }
    for (std::size_t k : phases[phase].planes_removed) {
      in << "unfix wall_" << k << "  # " << scene.walls[k].name << " removed at t = " << deck_number(phases[phase].start) << " s\n";
    }
    in << "# phase " << phase << ": from t = " << deck_number(phases[phase].start) << " s\n";
    std::string meshes;
    for (std::size_t p = 0; p < phases[phase].plates.size(); ++p) {
      const PlateBox& b = phases[phase].plates[p];
      const std::string name = "plate_" + std::to_string(phase) + "_" + std::to_string(p);
      const std::filesystem::path stl = dir / (name + ".stl");
      write_rectangle_stl(stl, name, b.normal_axis, b.sign, b.level, b.lo, b.hi);
      deck.meshes.push_back(stl);
      in << "fix " << name << " all mesh/surface file " << stl.filename().string() << " type 2\n";
      meshes += " " + name;
    }
    if (!meshes.empty()) {
      in << "fix " << plates << " all " << wall_fix << " mesh n_meshes " << phases[phase].plates.size() << " meshes"
         << meshes << " limitForce on\n";
    }
    in << "run " << phases[phase].run_upto << " upto\n";
  }

  // Only the differences this scene meets.
  deck.differences.push_back("normal: LIGGGHTS's hertz at coefficientRestitution " + deck_number(e_pp) + " (walls " +
                             deck_number(e_pw) + "), the damping of our c = " + deck_number(pp.damping) + " (walls " +
                             deck_number(pw.damping) + "); limitForce on keeps the normal force from pulling");
  if (pp.sliding_friction > 0.0 || pw.sliding_friction > 0.0) {
    deck.differences.push_back(
        std::string("tangential: LIGGGHTS's history spring with Mindlin's initial stiffness") +
        (pp.linear_tangential ? "" : ", linear up to the Coulomb cap (no (1 - x)^(3/2) softening)") +
        "; the cap is mu_s times the total normal force, its damping included (sandpile: the elastic part), and "
        "LIGGGHTS's own tangential damping, dropped while the contact slides");
  }
  if (rolling) {
    deck.differences.push_back("rolling: cdt, a torque coefficient x R* x F_n against the relative rolling of the two "
                               "spheres, with the coefficient mu_r / R* for two of the smallest spheres (sandpile: "
                               "mu_r F_cn against each sphere's own spin)");
  }
  if (phases.size() > 1) {
    deck.differences.push_back("wall contact history restarts at each cue (the plates' mesh fixes are re-created)");
  }
  if (scene.sink_below_height) {
    deck.differences.push_back("the sink deletes a sphere as its centre crosses it (sandpile: at its next neighbour-list rebuild)");
  }
  return deck;
}

}  // namespace sandpile
