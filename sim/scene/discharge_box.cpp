#include "sim/scene/discharge_box.hpp"

namespace sandpile {

void build_discharge_box(const DischargeBox& box, double d, Scene& scene) {
  const double half_width = 0.5 * box.width * d, thickness = box.thickness * d;
  const double plate_half = 0.5 * box.plate_width * d, plate_z = box.plate_height * d;
  auto& walls = scene.walls;
  walls.push_back(Wall::plane("floor", Vec3(0, 0, 0), Vec3(0, 0, 1)));
  walls.push_back(Wall::plane("left side", Vec3(-half_width, 0, 0), Vec3(1, 0, 0)));
  walls.push_back(Wall::plane("right side", Vec3(half_width, 0, 0), Vec3(-1, 0, 0)));
  walls.push_back(Wall::plane("front", Vec3(0, 0, 0), Vec3(0, 1, 0)));
  walls.push_back(Wall::plane("rear", Vec3(0, thickness, 0), Vec3(0, -1, 0)));
  // Rectangles are spanned so that edge_a x edge_b = +z: their normal faces the fill.
  const Vec3 across(0, thickness, 0);
  walls.push_back(Wall::rectangle("middle plate", Vec3(-plate_half, 0, plate_z),
                                  Vec3(2 * plate_half, 0, 0), across));
  Wall left_gate = Wall::rectangle("left gate", Vec3(-half_width, 0, plate_z),
                                   Vec3(half_width - plate_half, 0, 0), across);
  Wall right_gate = Wall::rectangle("right gate", Vec3(plate_half, 0, plate_z),
                                    Vec3(half_width - plate_half, 0, 0), across);
  left_gate.removed_at = right_gate.removed_at = box.gates_open_at;
  walls.push_back(left_gate);
  walls.push_back(right_gate);

  if (scene.fill) {
    const double r = 0.5 * d;
    scene.fill->region_min = Vec3(-half_width + r, r, plate_z + box.fill_clearance * d);
    scene.fill->region_max = Vec3(half_width - r, thickness - r, box.height * d - r);
  }
  scene.heap_region = HeapRegion{plate_z, -plate_half, plate_half};
  scene.rest_check_from = box.gates_open_at;
}

}  // namespace sandpile
