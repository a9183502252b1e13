#pragma once
// Off-screen rendering to PNG: the heap as real spheres coloured by a field, and the force
// network as tubes whose radius is proportional to the normal force. Starts its own Xvfb when
// there is no display (virtual_display.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/force_network.hpp"
#include "analysis/frame.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

struct RenderOptions {
  int width = 1200, height = 800;
  std::string view = "front";      // front (along +y), side (along -x), top, iso
  std::string color_by = "speed";  // heap: speed, height, id, contact_count; network: normal_force
  std::string colormap = "viridis";  // viridis, coolwarm, grey
  bool color_bar = true;
  // Network tubes: radius = this x |F_n| (metres per newton); 0 gives the strongest contact a
  // tube of radius 0.2 d. Fix it to compare frames: then stronger forces draw thicker tubes.
  double tube_radius_per_newton = 0.0;
  double diameter = 0.01;          // typical sphere diameter, for the automatic tube scale
};

// Throws std::runtime_error for an unknown view, field or colormap, or when rendering fails.
void render_heap(const Frame& frame, const std::vector<Wall>& walls, const RenderOptions& options,
                 const std::filesystem::path& png);
void render_network(const ForceNetwork& network, const RenderOptions& options, const std::filesystem::path& png);

}  // namespace sandpile
