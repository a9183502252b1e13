// LIGGGHTS and LAMMPS both ways: frames exported as LIGGGHTS dumps and LAMMPS data files read
// back unchanged through our readers; .gz dumps read as the plain ones; `[particles] from` imports
// a dump frame or a data file as the initial state; the LAMMPS deck's Tsuji damping inverts.
#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/formats/contact_dump_reader.hpp"
#include "analysis/formats/dump_reader.hpp"
#include "analysis/formats/lammps_data_file.hpp"
#include "analysis/formats/lammps_deck.hpp"
#include "analysis/formats/liggghts_writer.hpp"
#include "analysis/formats/particle_import.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_error.hpp"
#include "sim/scene/scene_parser.hpp"
#include "deck_refusal.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using sandpile::testing::temp_path;
using sandpile::testing::write_file;

namespace {

const std::filesystem::path kData = std::filesystem::path(SANDPILE_SOURCE_DIR) / "tests/data/liggghts";

// Three spheres, two touching pairs and one wall contact, with values that are not short decimals.
Frame sample_frame() {
  Frame f;
  f.step = 123456;
  f.time = 0.5;
  f.source = "sample";
  f.id = {0, 7, 3};
  f.position = {Vec3(0.1 / 3, -0.2, 0.05), Vec3(std::sqrt(2.0) / 100, -0.19, 0.0551), Vec3(-1e-3, 2e-4, 0.0049999)};
  f.velocity = {Vec3(1.0 / 7, 0, -2), Vec3(0, 0, 0), Vec3(-3e-9, 4e-12, 1.5)};
  f.angular_velocity = {Vec3(0, 1.0 / 3, 0), Vec3(-5, 0, 1e-20), Vec3(0, 0, 0)};
  f.radius = {0.005, 0.005 + 1.0 / 3e4, 0.005};
  FrameContact pair;
  pair.a = 0;
  pair.b = 7;
  pair.normal_force = Vec3(0.01 / 3, -2e-5, 0.9);
  pair.tangential_force = Vec3(1e-7, 2.0 / 3e3, -1e-4);
  FrameContact second = pair;
  second.a = 7;
  second.b = 3;
  second.normal_force *= -std::sqrt(3.0);
  FrameContact wall;
  wall.a = 3;
  wall.b = 5;
  wall.with_wall = true;
  wall.normal_force = Vec3(0, 0, 0.0128 / 9);
  wall.tangential_force = Vec3(3e-6, -1e-6, 0);
  wall.point = Vec3(-1e-3, 2e-4, 0.0);
  f.contacts = {pair, second, wall};
  return f;
}

template <class Write>
std::filesystem::path write_with(const std::string& name, Write write) {
  const auto path = temp_path(name);
  std::ofstream out(path);
  write(out);
  return path;
}

void expect_same_particles(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.position[i], b.position[i]) << i;
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
    EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << i;
    EXPECT_EQ(a.radius[i], b.radius[i]) << i;
  }
}

Frame read_back_liggghts(const std::filesystem::path& particles, const std::filesystem::path& pairs,
                         const std::filesystem::path& walls) {
  auto frames = read_dump_frames(particles);
  EXPECT_EQ(frames.size(), 1u);
  Frame f = frames.front();
  const auto pair_frames = read_contact_dump(pairs, liggghts_contact_columns(kExportedContactKeywords, false), false);
  const auto wall_frames = read_contact_dump(walls, liggghts_contact_columns(kExportedContactKeywords, true), true);
  EXPECT_EQ(pair_frames.size(), 1u);
  EXPECT_EQ(wall_frames.size(), 1u);
  attach_contacts(f, pair_frames.front());
  attach_contacts(f, wall_frames.front());
  return f;
}

// Writes `text` gzip-compressed, as `gzip` would.
std::filesystem::path write_gzip(const std::string& name, const std::string& text) {
  const auto path = temp_path(name);
  gzFile out = gzopen(path.c_str(), "wb");
  gzwrite(out, text.data(), unsigned(text.size()));
  gzclose(out);
  return path;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(LiggghtsExport, FrameRoundTripsThroughOurReadersExactly) {
  const Frame f = sample_frame();
  const DumpBox box = box_around(f);
  const auto particles = write_with("p.liggghts", [&](std::ostream& o) { write_liggghts_particles(o, f, box); });
  const auto pairs = write_with("p.local", [&](std::ostream& o) { write_liggghts_pair_contacts(o, f, box); });
  const auto walls = write_with("w.local", [&](std::ostream& o) { write_liggghts_wall_contacts(o, f, box); });
  const Frame back = read_back_liggghts(particles, pairs, walls);
  EXPECT_EQ(back.step, f.step);
  expect_same_particles(f, back);
  ASSERT_EQ(back.contacts.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(back.contacts[c].a, f.contacts[c].a);
    EXPECT_EQ(back.contacts[c].b, f.contacts[c].b);
    EXPECT_EQ(back.contacts[c].with_wall, f.contacts[c].with_wall);
    EXPECT_EQ(back.contacts[c].normal_force, f.contacts[c].normal_force);
    EXPECT_EQ(back.contacts[c].tangential_force, f.contacts[c].tangential_force);
  }
  EXPECT_EQ(back.contacts[2].point, f.contacts[2].point);  // wall contacts carry their point
  // The layout is that of LIGGGHTS's own files (tests/data/liggghts): same headers, same widths.
  const std::string own = read_text(kData / "contacts40000.local"), ours = read_text(pairs);
  const auto header = [](const std::string& text) { return text.substr(text.find("ITEM: ENTRIES"), text.find('\n', text.find("ITEM: ENTRIES")) - text.find("ITEM: ENTRIES")); };
  std::string own_header = header(own);
  while (!own_header.empty() && own_header.back() == ' ') own_header.pop_back();
  EXPECT_EQ(header(ours), own_header);
  for (const auto& p : {particles, pairs, walls}) std::filesystem::remove(p);
}

TEST(LiggghtsExport, LiggghtsOwnFramesComeBackUnchanged) {
  Frame f = read_dump_frames(kData / "dump40000.liggghts").front();
  attach_contacts(f, read_contact_dump(kData / "contacts40000.local",
                                       liggghts_contact_columns(kExportedContactKeywords, false), false)
                         .front());
  const DumpBox box = box_around(f);
  const auto particles = write_with("l.liggghts", [&](std::ostream& o) { write_liggghts_particles(o, f, box); });
  const auto pairs = write_with("l.local", [&](std::ostream& o) { write_liggghts_pair_contacts(o, f, box); });
  const auto walls = write_with("lw.local", [&](std::ostream& o) { write_liggghts_wall_contacts(o, f, box); });
  const Frame back = read_back_liggghts(particles, pairs, walls);
  expect_same_particles(f, back);
  ASSERT_EQ(back.contacts.size(), 133u);
  for (std::size_t c = 0; c < back.contacts.size(); ++c) {
    EXPECT_EQ(back.contacts[c].normal_force, f.contacts[c].normal_force);
    EXPECT_EQ(back.contacts[c].tangential_force, f.contacts[c].tangential_force);
  }
  for (const auto& p : {particles, pairs, walls}) std::filesystem::remove(p);
}

TEST(LammpsDataFile, RoundTripsPositionsRadiiVelocitiesAndSpins) {
  Frame f = sample_frame();
  for (auto& id : f.id) id += 1;  // LAMMPS ids are positive
  const auto path = write_with("data.lammps", [&](std::ostream& o) { write_lammps_data(o, f, 2500.0, box_around(f), "test"); });
  EXPECT_TRUE(looks_like_lammps_data(path));
  EXPECT_FALSE(looks_like_lammps_data(kData / "dump40000.liggghts"));
  const std::string text = read_text(path);
  EXPECT_NE(text.find("3 atoms\n1 atom types\n"), std::string::npos);
  EXPECT_NE(text.find("\nAtoms # sphere\n\n1 1 0.01 2500 "), std::string::npos);  // id type diameter density x y z
  expect_same_particles(f, read_lammps_data(path));
  std::filesystem::remove(path);
}

TEST(LammpsDataFile, MalformedFilesAreRefusedWithFileAndLine) {
  const std::string head = "title\n\n1 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # sphere\n\n";
  auto error_of = [](const std::string& text) {
    const auto path = write_file("bad.data", text);
    try {
      read_lammps_data(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(head + "1 1 0.01 2500 0.5 0.5\n").find("bad.data:12: Atoms: expected 7 columns"), std::string::npos);
  EXPECT_NE(error_of(head + "1 1 0 2500 0.5 0.5 0.5\n").find(":12: diameter must be positive"), std::string::npos);
  EXPECT_NE(error_of(head + "1 1 0.01 2500 0.5 x 0.5\n").find(":12: y: \"x\" is not a number"), std::string::npos);
  EXPECT_NE(error_of(head + "1 1 0.01 2500 0.5 0.5 0.5\n2 1 0.01 2500 0.5 0.5 0.7\n").find("header says 1 atoms but the Atoms section has 2"),
            std::string::npos);
  EXPECT_NE(error_of(head + "1 1 0.01 2500 0.5 0.5 0.5\n\nVelocities\n\n9 0 0 0 0 0 0\n").find("atom id 9 is not in the Atoms section"),
            std::string::npos);
  EXPECT_NE(error_of(head + "1 1 0.01 2500 0.5 0.5 0.5\n").size(), 1u);
  EXPECT_EQ(error_of(head + "1 1 0.01 2500 0.5 0.5 0.5 0 0 0\n"), "");  // image flags are allowed
}

TEST(CompressedDumps, GzipFilesReadAsThePlainOnes) {
  const auto plain = read_dump_frames(kData / "dump40000.liggghts");
  const auto gz = write_gzip("dump.liggghts.gz", read_text(kData / "dump40000.liggghts"));
  const auto compressed = read_dump_frames(gz);
  ASSERT_EQ(compressed.size(), 1u);
  expect_same_particles(plain.front(), compressed.front());
  const auto columns = liggghts_contact_columns(kExportedContactKeywords, false);
  const auto contacts_gz = write_gzip("contacts.local.gz", read_text(kData / "contacts40000.local"));
  const auto a = read_contact_dump(kData / "contacts40000.local", columns, false);
  const auto b = read_contact_dump(contacts_gz, columns, false);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b.front().contacts.size(), a.front().contacts.size());
  EXPECT_EQ(b.front().contacts.back().normal_force, a.front().contacts.back().normal_force);
  // A truncated archive is an error naming the file, never a silently shorter frame.
  std::string bytes = read_text(gz);
  const auto cut = temp_path("cut.liggghts.gz");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    read_dump_frames(cut);
    FAIL() << "a truncated .gz was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
  }
  for (const auto& p : {gz, contacts_gz, cut}) std::filesystem::remove(p);
}

namespace {

std::string scene_importing(const std::string& file, const std::string& extra = "") {
  return "[run]\nend_time = 0.1\n[material]\ndensity = 2500.0\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n"
         "[contact.particle_particle]\nsliding_friction = 0.4\nrolling_friction = 0.0\ndamping = 0.4\n"
         "[contact.particle_wall]\nsliding_friction = 0.4\nrolling_friction = 0.0\ndamping = 0.4\n"
         "[gravity]\nacceleration = [0.0, 0.0, -9.81]\n[particles]\nfrom = \"" + file + "\"\n" + extra +
         "[output]\ninterval = 0.05\n";
}

}  // namespace

TEST(ParticleImport, TakesTheLastDumpFrameOrAChosenOneOrADataFile) {
  // A dump of two frames; the scene names it relative to its own folder.
  const Frame f = sample_frame();
  Frame later = f;
  later.step += 1000;
  for (auto& x : later.position) x.z() += 0.01;
  const auto dump = write_with("import.liggghts", [&](std::ostream& o) {
    write_liggghts_particles(o, f, box_around(f));
    write_liggghts_particles(o, later, box_around(later));
  });
  const std::string scene_file = (dump.parent_path() / "scene.toml").string();
  Scene s = parse_scene(scene_importing(dump.filename().string()), scene_file);
  ASSERT_TRUE(s.particles_from.has_value());
  EXPECT_EQ(s.particles_from->path, dump.string());
  EXPECT_THROW(initial_particles(s), SceneError);  // not read yet: refused, not silently empty
  load_imported_particles(s);
  EXPECT_FALSE(s.particles_from.has_value());
  ASSERT_EQ(s.particles.size(), 3u);
  // In id order (0, 3, 7): the dump listed them as 0, 7, 3.
  EXPECT_EQ(s.particles[0].position, later.position[0]);
  EXPECT_EQ(s.particles[1].position, later.position[2]);
  EXPECT_EQ(s.particles[2].velocity, later.velocity[1]);
  EXPECT_EQ(s.particles[2].angular_velocity, later.angular_velocity[1]);
  EXPECT_EQ(s.particles[2].diameter, 2.0 * later.radius[1]);
  EXPECT_DOUBLE_EQ(s.neighbor_skin, 0.3 * 2.0 * later.radius[1]);
  EXPECT_EQ(initial_particles(s).size(), 3u);

  Scene first = parse_scene(scene_importing(dump.filename().string(), "frame = 0\n"), scene_file);
  load_imported_particles(first);
  EXPECT_EQ(first.particles[0].position, f.position[0]);

  Frame shifted = f;
  for (auto& id : shifted.id) id += 1;
  const auto data = write_with("import.data", [&](std::ostream& o) { write_lammps_data(o, shifted, 2500.0, box_around(f), "t"); });
  Scene from_data = parse_scene(scene_importing(data.string()), scene_file);
  load_imported_particles(from_data);
  ASSERT_EQ(from_data.particles.size(), 3u);
  EXPECT_EQ(from_data.particles[2].position, f.position[1]);  // id 8 = sandpile id 7
  std::filesystem::remove(dump);
  std::filesystem::remove(data);
}

TEST(ParticleImport, BadImportsAreRefusedNamingSceneAndFile) {
  EXPECT_THROW(parse_scene(scene_importing("x.liggghts", "count = 3\ndiameter = 0.01\n"), "s.toml"), SceneError);
  Scene missing = parse_scene(scene_importing("no-such-file.liggghts"), "/tmp/s.toml");
  try {
    load_imported_particles(missing);
    FAIL() << "a missing file was imported";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/s.toml: [particles] from: /tmp/no-such-file.liggghts: cannot open"),
              std::string::npos) << e.what();
  }
  Scene beyond = parse_scene(scene_importing((kData / "dump40000.liggghts").string(), "frame = 3\n"), "s.toml");
  EXPECT_THROW(load_imported_particles(beyond), SceneError);
}

TEST(LammpsDeck, TsujiDampingInvertsAndRefusesWhatItCannotExpress) {
  for (double alpha : {0.05, 0.4, 0.8485, 1.2}) {
    EXPECT_NEAR(lammps_tsuji_alpha(lammps_tsuji_restitution_for(alpha)), alpha, 1e-12);
  }
  EXPECT_THROW(lammps_tsuji_restitution_for(1.3), std::runtime_error);
}

// A scene the deck cannot express is refused naming the scene file and key, and leaves no file.
TEST(LammpsDeck, RefusesWhatLammpsCannotTakeNamingTheKeyBeforeWritingAnything) {
  const auto refusal = [](const Scene& scene, const std::string& name) {
    return sandpile::testing::deck_refusal(write_lammps_deck, scene, name);
  };
  const Scene ci = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_ci.toml");
  Scene damped = ci;
  damped.particle_wall.damping = 0.61;  // alpha = 0.61 sqrt(9/2) = 1.294, beyond Tsuji's alpha(e = 0) = 1.2728
  const std::string damping = refusal(damped, "lammps_damping");
  EXPECT_NE(damping.find("zhou2001_ci.toml: [contact.particle_wall] damping = 0.61"), std::string::npos) << damping;
  Scene tilted = ci;
  tilted.walls.push_back(Wall::plane("tilted", Vec3::Zero(), Vec3(1.0, 0.0, 1.0).normalized()));
  const std::string plane = refusal(tilted, "lammps_tilted");
  EXPECT_NE(plane.find("zhou2001_ci.toml: wall \"tilted\": only axis-aligned planes"), std::string::npos) << plane;
  Scene slanted = ci;
  Wall& plate = *std::find_if(slanted.walls.begin(), slanted.walls.end(), [](const Wall& w) { return w.shape == WallShape::rectangle; });
  plate.normal = Vec3(0.0, 0.6, 0.8);
  const std::string rectangle = refusal(slanted, "lammps_slanted");
  EXPECT_NE(rectangle.find("zhou2001_ci.toml: wall \"" + plate.name + "\": only axis-aligned rectangles"), std::string::npos)
      << rectangle;
  // Flat, but turned about the vertical: its normal is the z axis, its edges are not x and y.
  Scene turned = ci;
  turned.walls.push_back(Wall::rectangle("turned", Vec3(0.0, 0.0, 0.05), Vec3(0.006, 0.008, 0.0), Vec3(-0.008, 0.006, 0.0)));
  ASSERT_NEAR(turned.walls.back().normal.z(), 1.0, 1e-12);
  const std::string turned_message = refusal(turned, "lammps_turned");
  EXPECT_NE(turned_message.find("zhou2001_ci.toml: wall \"turned\": only axis-aligned rectangles"), std::string::npos)
      << turned_message;
  // At the limit itself, c = 1.2728 / sqrt(9/2), the deck is written.
  Scene limit = ci;
  limit.particle_wall.damping = lammps_tsuji_alpha(0.0) / std::sqrt(4.5);
  EXPECT_NO_THROW(check_lammps_deck(limit));
}

TEST(LammpsDeck, CiSceneBecomesADeckWithItsWallsGatesAndDumps) {
  const Scene scene = load_scene(std::filesystem::path(SANDPILE_SOURCE_DIR) / "data/scenes/zhou2001_ci.toml");
  const auto dir = temp_path("deck");
  std::filesystem::create_directories(dir);
  const LammpsDeck deck = write_lammps_deck(scene, dir);
  const std::string in = read_text(deck.input);
  // c = 0.4 is Tsuji's alpha = 0.4 sqrt(9/2); LAMMPS gets the e whose alpha that is.
  const double e = lammps_tsuji_restitution_for(0.4 * std::sqrt(4.5));
  std::ostringstream coefficient;
  coefficient.precision(10);
  coefficient << "hertz/material 2160000 " << e << " 0.3 damping tsuji";
  EXPECT_NE(in.find("pair_coeff * * " + coefficient.str()), std::string::npos) << in;
  EXPECT_NE(in.find("zplane 0 NULL"), std::string::npos);                 // floor
  EXPECT_NE(in.find("xplane -0.12 NULL"), std::string::npos);             // left side
  EXPECT_NE(in.find("xplane NULL 0.12"), std::string::npos);              // right side
  // Closed: the plate and both gates are one 24 d plate; open (t = 0.6 s): the 16 d plate alone.
  EXPECT_NE(in.find("region plate_0_0 block -0.12 0.12 0 0.02 0.1199 0.12 side out"), std::string::npos) << in;
  EXPECT_NE(in.find("unfix plate_0_0\n"), std::string::npos);
  EXPECT_NE(in.find("region plate_1_0 block -0.08 0.08 0 0.02 0.1199 0.12 side out"), std::string::npos) << in;
  EXPECT_NE(in.find("dump particles all custom"), std::string::npos);
  EXPECT_NE(in.find("fix sink all evaporate"), std::string::npos);
  // Ranks cut by recursive bisection, set before the spheres are read and re-cut as they flow.
  EXPECT_LT(in.find("comm_style tiled\n"), in.find("read_data "));
  EXPECT_GT(in.find("balance 1.1 rcb\n"), in.find("read_data "));
  EXPECT_NE(in.find("fix balance all balance 1000 1.1 rcb\n"), std::string::npos);
  EXPECT_NE(in.find("neigh_modify delay 0 every 1 check yes\n"), std::string::npos);
  // The data file holds the same random fill as `sandpile run` starts from, ids from 1.
  const Frame data = read_lammps_data(deck.data);
  const auto particles = initial_particles(scene);
  ASSERT_EQ(data.size(), particles.size());
  EXPECT_EQ(data.id.front(), 1);
  EXPECT_EQ(data.position[17], particles[17].position);
  std::filesystem::remove_all(dir);
}
