// Contact dumps of LIGGGHTS (pair/gran/local + dump local) and LAMMPS (property/local patom1
// patom2 + pair/local fx fy fz), attached to the particle frame of the same timestep, and the
// force network with its slab selector.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "temp_files.hpp"
#include <fstream>

#include "analysis/formats/contact_dump_reader.hpp"
#include "analysis/formats/dump_reader.hpp"
#include "analysis/force_network.hpp"

using namespace sandpile;
using sandpile::testing::write_file;

namespace {

// compute pgl all pair/gran/local id force_normal force_tangential pos (written in compute order:
// pos, id, force_normal, force_tangential).
const char* kLiggghtsPairs = R"(ITEM: TIMESTEP
2000
ITEM: NUMBER OF ENTRIES
2
ITEM: BOX BOUNDS ff ff ff
-0.2 0.2
0 0.04
0 0.6
ITEM: ENTRIES c_pgl[1] c_pgl[2] c_pgl[3] c_pgl[4] c_pgl[5] c_pgl[6] c_pgl[7] c_pgl[8] c_pgl[9] c_pgl[10] c_pgl[11] c_pgl[12] c_pgl[13] c_pgl[14] c_pgl[15]
0 0 0.205 0 0 0.215 1 2 0 0 0 -0.02 0.001 0 0
0.01 0 0.205 0 0 0.215 3 2 0 -0.01 0 -0.01 0 0 0.002
)";

Frame three_spheres() {
  Frame f;
  f.step = 2000;
  for (int k = 0; k < 3; ++k) {
    f.id.push_back(k + 1);
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
    f.radius.push_back(0.005);
  }
  f.position = {Vec3(0, 0, 0.205), Vec3(0, 0, 0.215), Vec3(0.01, 0, 0.205)};
  return f;
}

}  // namespace

TEST(ContactDumps, LiggghtsKeywordsExpandInTheComputesOrder) {
  const auto columns = liggghts_contact_columns({"id", "force_normal", "force_tangential", "pos"}, false);
  ASSERT_EQ(columns.size(), 15u);
  EXPECT_EQ(columns[0], "x1");
  EXPECT_EQ(columns[6], "id1");
  EXPECT_EQ(columns[8], "skip");  // the periodicity flag
  EXPECT_EQ(columns[9], "fnx");
  EXPECT_EQ(columns[14], "ftz");
  EXPECT_EQ(liggghts_contact_columns({"id"}, true), (std::vector<std::string>{"wall", "skip", "id1"}));
  EXPECT_THROW(liggghts_contact_columns({"forces"}, false), std::invalid_argument);
}

TEST(ContactDumps, LiggghtsPairDumpAttachesToItsTimestep) {
  const auto path = write_file("pgl.dump", kLiggghtsPairs);
  const auto frames = read_contact_dump(path, liggghts_contact_columns({"pos", "id", "force_normal", "force_tangential"}, false), false);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].contacts.size(), 2u);
  Frame f = three_spheres();
  attach_contacts(f, frames[0]);
  ASSERT_EQ(f.contacts.size(), 2u);
  EXPECT_EQ(f.contacts[1].a, 3);
  EXPECT_EQ(f.contacts[1].b, 2);
  EXPECT_DOUBLE_EQ(f.contacts[0].normal_force.z(), -0.02);
  EXPECT_DOUBLE_EQ(f.contacts[1].tangential_force.z(), 0.002);
  std::filesystem::remove(path);
}

TEST(ContactDumps, LammpsTotalForceIsSplitAlongTheLineOfCentres) {
  // compute p all property/local patom1 patom2; compute f all pair/local fx fy fz
  const std::string lammps = "ITEM: TIMESTEP\n2000\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                             "ITEM: ENTRIES c_p[1] c_p[2] c_f[1] c_f[2] c_f[3]\n1 2 0.003 0 -0.04\n";
  const auto path = write_file("lammps.local", lammps);
  const auto frames = read_contact_dump(path, {"id1", "id2", "fx", "fy", "fz"}, false);
  Frame f = three_spheres();
  attach_contacts(f, frames.at(0));
  ASSERT_EQ(f.contacts.size(), 1u);
  // Spheres 1 and 2 are stacked along z: the z part is normal, the x part tangential.
  EXPECT_NEAR(f.contacts[0].normal_force.z(), -0.04, 1e-15);
  EXPECT_NEAR(f.contacts[0].normal_force.x(), 0.0, 1e-15);
  EXPECT_NEAR(f.contacts[0].tangential_force.x(), 0.003, 1e-15);
  std::filesystem::remove(path);
}

TEST(ContactDumps, HeaderThatDisagreesWithTheColumnsIsRefused) {
  const auto path = write_file("short.dump", kLiggghtsPairs);
  try {
    read_contact_dump(path, {"id1", "id2", "fx", "fy", "fz"}, false);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.dump:9: the header has 15 columns but 5 column meanings were given"),
              std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_contact_dump(path, {"id1", "fx", "fy", "fz"}, false), std::invalid_argument);  // no id2
}

TEST(ForceNetwork, SticksJoinCentresAndSlabsSelectByMidpoint) {
  const auto path = write_file("pgl2.dump", kLiggghtsPairs);
  Frame f = three_spheres();
  attach_contacts(f, read_contact_dump(path, liggghts_contact_columns({"pos", "id", "force_normal", "force_tangential"}, false), false)[0]);
  std::filesystem::remove(path);
  const ForceNetwork all = force_network(f, std::nullopt, std::nullopt);
  ASSERT_EQ(all.sticks.size(), 2u);
  EXPECT_EQ(all.sticks[0].from, Vec3(0, 0, 0.205));
  EXPECT_EQ(all.sticks[0].to, Vec3(0, 0, 0.215));
  EXPECT_NEAR(all.sticks[0].normal_force, 0.02, 1e-15);
  EXPECT_NEAR(all.max_normal_force, 0.02, 1e-15);  // |(0, 0, -0.02)| > |(-0.01, 0, -0.01)|
  EXPECT_NEAR(all.mean_normal_force, 0.5 * (0.02 + std::hypot(0.01, 0.01)), 1e-15);
  // A side-view slab 4 mm deep about x = 0: the 1-2 stick (midpoint x = 0) only.
  const ForceNetwork slab = force_network(f, std::nullopt, Slab{0, 0.0, 0.004});
  ASSERT_EQ(slab.sticks.size(), 1u);
  EXPECT_EQ(slab.sticks[0].a, 1);
}

TEST(ContactDumps, RealLiggghtsOutputReadsConsistently) {
  // Files written by LIGGGHTS itself (tests/data/liggghts/in.pour): the particle dump and the
  // pair/gran/local dump of the same step. Every contact's ids exist, and its normal force lies
  // along the line of centres pointing from 2 to 1: the force on particle 1, as we read it.
  const std::filesystem::path data = std::filesystem::path(SANDPILE_SOURCE_DIR) / "tests/data/liggghts";
  const auto frames = read_dump_frames(data / "dump40000.liggghts");
  ASSERT_EQ(frames.size(), 1u);
  Frame f = frames[0];
  EXPECT_EQ(f.step, 40000);
  EXPECT_EQ(f.size(), 69u);
  const auto contacts = read_contact_dump(data / "contacts40000.local",
                                          liggghts_contact_columns({"pos", "id", "force_normal", "force_tangential"}, false), false);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].contacts.size(), 133u);
  attach_contacts(f, contacts[0]);
  const ForceNetwork network = force_network(f, std::nullopt, std::nullopt);
  ASSERT_EQ(network.sticks.size(), 133u) << "a contact named an id the particle dump does not have";
  for (std::size_t k = 0; k < f.contacts.size(); ++k) {
    const Vec3 n = (network.sticks[k].to - network.sticks[k].from).normalized();
    const Vec3& fn = f.contacts[k].normal_force;
    EXPECT_LT(fn.cross(n).norm(), 1e-4 * fn.norm());
    EXPECT_LT(fn.dot(n), 0.0);
  }
}
