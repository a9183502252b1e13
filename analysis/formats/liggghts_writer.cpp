#include "analysis/formats/liggghts_writer.hpp"

#include <limits>
#include <unordered_map>

namespace sandpile {
namespace {

// 17 significant digits: a double read back is the double written.
constexpr int kDigits = std::numeric_limits<double>::max_digits10;

void header(std::ostream& out, const Frame& frame, const DumpBox& box, const char* count_item,
            std::size_t count) {
  out << "ITEM: TIMESTEP\n" << frame.step << "\n"
      << "ITEM: " << count_item << "\n" << count << "\n"
      << "ITEM: BOX BOUNDS ff ff ff\n";
  for (int k = 0; k < 3; ++k) out << box.lo[k] << " " << box.hi[k] << "\n";
}

void put(std::ostream& out, const Vec3& v) { out << " " << v.x() << " " << v.y() << " " << v.z(); }

// The ENTRIES header of a dump local of compute ID: c_ID[1] .. c_ID[columns].
void entries_header(std::ostream& out, const char* compute, int columns) {
  out << "ITEM: ENTRIES";
  for (int k = 1; k <= columns; ++k) out << " c_" << compute << "[" << k << "]";
  out << "\n";
}

// Row of each particle id (frame.size() for an id the frame lacks).
class RowOf {
 public:
  explicit RowOf(const Frame& frame) : size_(frame.size()) {
    for (std::size_t i = 0; i < frame.size(); ++i) row_.emplace(frame.id[i], i);
  }
  std::size_t operator()(std::int64_t id) const {
    const auto at = row_.find(id);
    return at == row_.end() ? size_ : at->second;
  }

 private:
  std::size_t size_;
  std::unordered_map<std::int64_t, std::size_t> row_;
};

}  // namespace

DumpBox box_around(const Frame& frame) {
  DumpBox box;
  if (frame.size() == 0) return box;
  box.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  box.hi = -box.lo;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    box.lo = box.lo.cwiseMin(frame.position[i] - Vec3::Constant(frame.radius[i]));
    box.hi = box.hi.cwiseMax(frame.position[i] + Vec3::Constant(frame.radius[i]));
  }
  return box;
}

void write_liggghts_particles(std::ostream& out, const Frame& frame, const DumpBox& box) {
  out.precision(kDigits);
  header(out, frame, box, "NUMBER OF ATOMS", frame.size());
  out << "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius\n";
  for (std::size_t i = 0; i < frame.size(); ++i) {
    out << frame.id[i] << " 1";
    put(out, frame.position[i]);
    put(out, frame.velocity[i]);
    put(out, frame.angular_velocity[i]);
    out << " " << frame.radius[i] << "\n";
  }
}

void write_liggghts_pair_contacts(std::ostream& out, const Frame& frame, const DumpBox& box) {
  out.precision(kDigits);
  std::vector<const FrameContact*> pairs;
  for (const FrameContact& c : frame.contacts) if (!c.with_wall) pairs.push_back(&c);
  header(out, frame, box, "NUMBER OF ENTRIES", pairs.size());
  entries_header(out, "pgl", 15);
  const RowOf row_of(frame);
  for (const FrameContact* c : pairs) {
    const std::size_t a = row_of(c->a), b = row_of(c->b);
    put(out, a < frame.size() ? frame.position[a] : c->point);
    put(out, b < frame.size() ? frame.position[b] : c->point);
    out << " " << c->a << " " << c->b << " 0";  // the third id column: periodic image flag
    put(out, c->normal_force);
    put(out, c->tangential_force);
    out << "\n";
  }
}

void write_liggghts_wall_contacts(std::ostream& out, const Frame& frame, const DumpBox& box) {
  out.precision(kDigits);
  std::vector<const FrameContact*> walls;
  for (const FrameContact& c : frame.contacts) if (c.with_wall) walls.push_back(&c);
  header(out, frame, box, "NUMBER OF ENTRIES", walls.size());
  entries_header(out, "wgl", 15);
  const RowOf row_of(frame);
  for (const FrameContact* c : walls) {
    const std::size_t a = row_of(c->a);
    put(out, a < frame.size() ? frame.position[a] : c->point);
    put(out, c->point);
    out << " " << c->b << " 0 " << c->a;  // wall, triangle (none), particle
    put(out, c->normal_force);
    put(out, c->tangential_force);
    out << "\n";
  }
}

}  // namespace sandpile
