// libFuzzer target: any bytes as a LIGGGHTS/LAMMPS dump custom file. std::runtime_error naming the
// file and line is the expected answer to bad input; anything else is a bug.
#include <stdexcept>

#include "analysis/formats/dump_reader.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    for (const sandpile::Frame& f : sandpile::read_dump_frames(sandpile::fuzz::write_input(data, size))) {
      if (f.position.size() != f.size() || f.radius.size() != f.size()) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
