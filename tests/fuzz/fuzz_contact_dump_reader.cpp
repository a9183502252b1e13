// libFuzzer target: any bytes as a dump local contact file, read twice (LIGGGHTS pair/gran/local
// columns with split forces; LAMMPS-style id1 id2 fx fy fz, total force split on attaching) and
// attached to a fixed frame of three spheres. std::runtime_error is the expected answer
// to bad input (a contact naming an unknown sphere included); anything else is a bug.
#include <stdexcept>

#include "analysis/formats/contact_dump_reader.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::vector<std::string>> layouts{
      sandpile::liggghts_contact_columns({"pos", "id", "force_normal", "force_tangential"}, false),
      {"id1", "id2", "fx", "fy", "fz"}};
  sandpile::Frame frame;
  for (std::int64_t id = 1; id <= 3; ++id) {
    frame.id.push_back(id);
    frame.position.emplace_back(0.01 * double(id), 0.0, 0.0);
    frame.velocity.push_back(sandpile::Vec3::Zero());
    frame.angular_velocity.push_back(sandpile::Vec3::Zero());
    frame.radius.push_back(0.005);
  }
  const auto path = sandpile::fuzz::write_input(data, size);
  for (const auto& columns : layouts) {
    try {
      for (const sandpile::ContactFrame& c : sandpile::read_contact_dump(path, columns, false)) {
        sandpile::Frame copy = frame;
        sandpile::attach_contacts(copy, c);
        for (const auto& contact : copy.contacts) {
          if (!contact.normal_force.allFinite() || !contact.tangential_force.allFinite()) __builtin_trap();
        }
      }
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
