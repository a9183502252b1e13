#pragma once
// The message a deck writer (write_lammps_deck, write_liggghts_deck) refuses a scene with, checking
// that the refusal left its directory empty: both decks promise to check before writing anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "temp_files.hpp"

namespace sandpile::testing {

template <class WriteDeck, class Scene>
std::string deck_refusal(WriteDeck write_deck, const Scene& scene, const std::string& name) {
  const auto dir = temp_path(name);
  std::filesystem::create_directories(dir);
  std::string message;
  try {
    write_deck(scene, dir);
    ADD_FAILURE() << name << ": the deck was written";
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << name << ": a refused deck left files behind";
  std::filesystem::remove_all(dir);
  return message;
}

}  // namespace sandpile::testing
