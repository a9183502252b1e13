#include "analysis/formats/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "analysis/formats/deck_geometry.hpp"
#include "analysis/formats/lammps_data_file.hpp"

namespace sandpile {
namespace {

// Our damping c sqrt(6 m* E* a) is Tsuji's alpha sqrt(m* k_n) with k_n = 4/3 E* a: alpha = c sqrt(9/2).
constexpr double kAlphaPerDamping = 2.1213203435596424;

// How often the deck re-cuts the ranks' domains: a cut costs about one step of communication, and
// in 1000 steps (about 0.05 s of the base scene) a flowing heap moves a few diameters at most.
constexpr int kRebalanceSteps = 1000;

// The granular model arguments of one pairing (pair_coeff or wall fix).
std::string model_arguments(const Scene& scene, const ContactCoefficients& c, double youngs_modulus,
                            double reduced_radius, double reduced_mass, double inertia) {
  const double nu = scene.material.poisson_ratio;
  std::ostringstream s;
  s << "hertz/material " << deck_number(youngs_modulus) << " ";
  if (c.damping > 0.0) {
    s << deck_number(lammps_tsuji_restitution_for(kAlphaPerDamping * c.damping)) << " " << deck_number(nu)
      << " damping tsuji";
  } else {
    s << "0 " << deck_number(nu) << " damping velocity";
  }
  // Tangential damping: ours at x = 0 is sqrt(8 (1 - nu) / (3 (2 - nu))) times the normal one.
  const double tangential_damping = c.damping > 0.0 ? std::sqrt(8.0 * (1.0 - nu) / (3.0 * (2.0 - nu))) : 0.0;
  s << " tangential mindlin NULL " << deck_number(tangential_damping) << " " << deck_number(c.sliding_friction);
  if (c.rolling_friction > 0.0) {
    // The rolling spring's cap mu_roll F_n times the lever R* is our torque mu_r F_cn. Its
    // stiffness is the tangential one, k_t a, at the overlap a sphere's weight makes; critically
    // damped, so the spring does not ring.
    const double weight = reduced_mass * std::max(scene.gravity.norm(), 1e-300);
    const double effective = scene.material.effective_modulus();
    const double overlap = std::pow(weight / ((4.0 / 3.0) * effective * std::sqrt(reduced_radius)), 2.0 / 3.0);
    const double k_roll = 2.0 * scene.material.youngs_modulus / ((1.0 + nu) * (2.0 - nu)) * std::sqrt(reduced_radius * overlap);
    const double gamma_roll = 2.0 * std::sqrt(k_roll * inertia) / reduced_radius;
    s << " rolling sds " << deck_number(k_roll) << " " << deck_number(gamma_roll) << " "
      << deck_number(c.rolling_friction / reduced_radius);
  }
  s << " limit_damping";
  return s.str();
}

}  // namespace

double lammps_tsuji_alpha(double e) {
  const double c[7] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double value = 0.0;
  for (int k = 6; k >= 0; --k) value = value * e + c[k];
  return value;
}

double lammps_tsuji_restitution_for(double alpha) {
  if (alpha > lammps_tsuji_alpha(0.0)) {
    throw std::runtime_error("a damping of alpha = " + deck_number(alpha) + " (c = " + deck_number(alpha / kAlphaPerDamping) +
                             ") is beyond LAMMPS's Tsuji damping, whose largest alpha is 1.2728 (c = 0.600)");
  }
  double low = 0.0, high = 1.0;  // alpha(low) >= alpha >= alpha(high)
  for (int k = 0; k < 60; ++k) {
    const double middle = 0.5 * (low + high);
    (lammps_tsuji_alpha(middle) > alpha ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

void check_lammps_deck(const Scene& scene) {
  for (const NamedPairing& pairing : named_pairings(scene)) {
    const double damping = pairing.coefficients->damping;
    if (!(damping >= 0.0 && kAlphaPerDamping * damping <= lammps_tsuji_alpha(0.0))) {
      throw std::runtime_error(damping_key(scene, pairing) + ": LAMMPS's Tsuji damping cannot express it (its largest alpha is " +
                               deck_number(lammps_tsuji_alpha(0.0)) + ", which is c = " +
                               deck_number(lammps_tsuji_alpha(0.0) / kAlphaPerDamping) + ")");
    }
  }
  refuse_what_decks_cannot_hold(scene, "LAMMPS");
}

LammpsDeck write_lammps_deck(const Scene& scene, const std::filesystem::path& dir) {
  check_lammps_deck(scene);  // before any file is written, so a refused scene leaves none behind
  const DeckStart start = deck_start(scene);
  const Frame& initial = start.spheres;
  const DumpBox& box = start.box;
  const double smallest = start.smallest_diameter;
  const double time_step = start.time_step;
  LammpsDeck deck;
  deck.input = dir / "in.sandpile";
  deck.data = dir / "data.initial.lammps";

  {
    std::ofstream data(deck.data);
    if (!data) throw std::runtime_error(deck.data.string() + ": cannot write");
    write_lammps_data(data, initial, scene.material.density, box,
                      "LAMMPS data file (atom_style sphere): the initial spheres of " + scene.source_path +
                          " (sandpile id + 1)");
  }

  // Coefficients for two of the smallest spheres (pairs) and one against a wall.
  const double r = 0.5 * smallest;
  const double mass = scene.material.density * std::numbers::pi * smallest * smallest * smallest / 6.0;
  const double inertia = 0.4 * mass * r * r;
  const double nu = scene.material.poisson_ratio;
  // LAMMPS 29 Sep 2021's wall/gran takes E* = E / (2 (1 - nu)) for hertz/material (its pair style
  // takes E / (2 (1 - nu^2))): giving the walls E / (1 + nu) makes both our E*.
  const std::string pair_model =
      model_arguments(scene, scene.particle_particle, scene.material.youngs_modulus, 0.5 * r, 0.5 * mass, inertia);
  const std::string wall_model =
      model_arguments(scene, scene.particle_wall, scene.material.youngs_modulus / (1.0 + nu), r, mass, inertia);

  const std::int64_t every = std::max<std::int64_t>(1, std::llround(scene.output_interval / time_step));

  std::ofstream in(deck.input);
  if (!in) throw std::runtime_error(deck.input.string() + ": cannot write");
  in << "# LAMMPS deck of " << scene.source_path << ", written by `sandpile export --lammps-input`.\n"
     << "# Run: mpirun -np 4 lmp -in in.sandpile. How its contact model differs from sandpile's:\n"
     << "# docs/MODEL.md, \"Model differences in the LAMMPS deck\". Tested with LAMMPS 29 Sep 2021.\n"
     << "units si\natom_style sphere\natom_modify map array\nboundary m m m\nnewton off\ncomm_modify vel yes\n"
     // Ranks own cells of a recursive bisection of the spheres, not slabs of the box: a heap sits
     // in the box's lower part, so equal slabs would leave most spheres to one rank
     // (bench/lammps_scaling measures both; docs/SCALING.md).
     << "comm_style tiled\n"
     << "read_data " << deck.data.filename().string() << "\n"
     << "neighbor " << deck_number(scene.neighbor_skin) << " bin\n"
     // Rebuilt as soon as a sphere may have moved half the skin (checked every step), as our own
     // grid does: granular flow has no typical delay to wait out.
     << "neigh_modify delay 0 every 1 check yes\n"
     << "pair_style granular\npair_coeff * * " << pair_model << "\n"
     << "timestep " << deck_number(time_step) << "\n"
     << "balance 1.1 rcb\n"  // once the spheres and the pair's cutoff are known
     << "fix integrate all nve/sphere\n"
     // Re-cut as the spheres flow (fill, discharge), when the busiest rank holds 10% more than the
     // mean; checked every kRebalanceSteps steps.
     << "fix balance all balance " << kRebalanceSteps << " 1.1 rcb\n";
  if (scene.gravity.norm() > 0.0) {
    const Vec3 g = scene.gravity;
    in << "fix gravity all gravity " << deck_number(g.norm()) << " vector " << deck_number(g.x()) << " "
       << deck_number(g.y()) << " " << deck_number(g.z()) << "\n";
  }
  if (scene.sink_below_height) {
    in << "region sink block INF INF INF INF INF " << deck_number(*scene.sink_below_height) << " units box\n"
       << "fix sink all evaporate 100 1000000000 sink 4242\n";
  }
  // Planes stay until removed; rectangles are re-created per phase so that coplanar neighbours
  // (plate and closed gate) act as one plate.
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const Wall& w = scene.walls[k];
    if (w.shape != WallShape::plane || !stands_at_start(w)) continue;
    const int a = axis_of(w.normal);  // axis-aligned: check_lammps_deck
    const std::string level = deck_number(w.point[a]);
    in << "fix wall_" << k << " all wall/gran granular " << wall_model << " " << kDeckAxis[a] << "plane "
       << (w.normal[a] > 0 ? level + " NULL" : "NULL " + level) << "  # " << w.name << "\n";
  }
  in << "compute contact_ids all property/local patom1 patom2 cutoff radius\n"
     << "compute contact_forces all pair/local fx fy fz p1 p2 p3 cutoff radius\n"
     << "dump particles all custom " << every << " particles.*.lammps id type x y z vx vy vz omegax omegay omegaz radius\n"
     << "dump contacts all local " << every << " contacts.*.lammps c_contact_ids[1] c_contact_ids[2] "
     << "c_contact_forces[1] c_contact_forces[2] c_contact_forces[3] c_contact_forces[4] c_contact_forces[5] "
        "c_contact_forces[6]\n"
     << "thermo " << every << "\nthermo_style custom step time atoms ke\n";

  const std::vector<DeckPhase> phases = deck_phases(scene, time_step);
  for (std::size_t phase = 0; phase < phases.size(); ++phase) {
    if (phase > 0) {
      for (std::size_t p = 0; p < phases[phase - 1].plates.size(); ++p) in << "unfix plate_" << phase - 1 << "_" << p << "\n";
    }
    for (std::size_t k : phases[phase].planes_removed) {
      in << "unfix wall_" << k << "  # " << scene.walls[k].name << " removed at t = " << deck_number(phases[phase].start) << " s\n";
    }
    in << "# phase " << phase << ": from t = " << deck_number(phases[phase].start) << " s\n";
    for (std::size_t p = 0; p < phases[phase].plates.size(); ++p) {
      const PlateBox& b = phases[phase].plates[p];
      // A block a hundredth of a diameter thick behind the face; particles meet it from outside.
      Vec3 lo = b.lo, hi = b.hi;
      const double thickness = 0.01 * smallest;
      if (b.sign > 0) lo[b.normal_axis] = b.level - thickness, hi[b.normal_axis] = b.level;
      else lo[b.normal_axis] = b.level, hi[b.normal_axis] = b.level + thickness;
      const std::string name = "plate_" + std::to_string(phase) + "_" + std::to_string(p);
      in << "region " << name << " block " << deck_number(lo.x()) << " " << deck_number(hi.x()) << " " << deck_number(lo.y()) << " "
         << deck_number(hi.y()) << " " << deck_number(lo.z()) << " " << deck_number(hi.z()) << " side out units box\n"
         << "fix " << name << " all wall/gran/region granular " << wall_model << " region " << name << "\n";
    }
    in << "run " << phases[phase].run_upto << " upto\n";
  }

  const auto& pp = scene.particle_particle;
  deck.differences = {
      "Tsuji damping at LAMMPS's e for alpha = " + deck_number(kAlphaPerDamping * pp.damping) +
          ": the same normal damping as c = " + deck_number(pp.damping),
      "tangential: linear Mindlin stiffness up to the Coulomb cap (no (1 - x)^(3/2) softening), cap on the total "
      "normal force",
      pp.epsd_rolling
          ? std::string("rolling: sds spring-dashpot on relative rolling, capped at mu_r F_n, as the scene's EPSD model, "
                        "but with the tangential stiffness and critical damping (sandpile: 2.25 k_n mu_r^2, eta_r)") +
                (pp.rolling_torsion ? "; the twist about the normal is not resisted (sandpile: epsd_torsion resists it)" : "")
          : "rolling: sds spring-dashpot on relative rolling, capped at mu_r F_n (sandpile: mu_r F_cn against each "
            "sphere's own spin)",
      "wall contact history restarts at each cue (the wall fixes are re-created)"};
  return deck;
}

}  // namespace sandpile
