#include "sim/scene/insertion_reader.hpp"

#include <cmath>
#include <sstream>

#include "sim/scene/scene_limits.hpp"

namespace sandpile {
namespace {

// Random sequential addition jams near a solid fraction of 0.38: a batch is refused above the
// random fill's own limit, 0.30 of the region's volume.
constexpr double kMaxBatchFraction = 0.30;

InsertionRegion read_region(TableReader t) {
  InsertionRegion region;
  const std::string expected = "\"box\" (keys min, max) or \"cylinder\" (keys base_centre, radius, height, optional axis)";
  const std::string type = t.string("type", expected);
  if (type == "box") {
    region.shape = InsertionRegion::Shape::box;
    region.min = t.vector("min", "m, the lower corner");
    region.max = t.vector("max", "m, the upper corner");
    if (!((region.max - region.min).array() > 0.0).all()) t.fail("max", "above min in x, y and z");
  } else if (type == "cylinder") {
    region.shape = InsertionRegion::Shape::cylinder;
    region.base_centre = t.vector("base_centre", "m, the centre of its lower end face");
    if (t.has("axis")) region.axis = t.unit_vector("axis");
    region.radius = t.positive("radius", "m");
    region.height = t.positive("height", "m, its length along the axis");
  } else {
    t.fail("type", expected);
  }
  t.finish();
  return region;
}

}  // namespace

std::string read_stream_rate(TableReader& t, const std::string& number_key, InsertionSpec& spec) {
  if (t.has(number_key) == t.has("mass_rate")) {
    t.fail(number_key, "one of " + number_key + " (spheres per second) or mass_rate (kg/s)");
  }
  if (t.has(number_key)) {
    spec.number_rate = t.positive(number_key, "spheres per second");
    return number_key;
  }
  spec.mass_rate = t.positive("mass_rate", "kg/s");
  return "mass_rate";
}

Insertion planned_insertion(TableReader& t, const InsertionSpec& spec, const Scene& scene, const StreamKeys& keys) {
  const double largest = spec.size_distribution ? truncation(*spec.size_distribution).max : spec.diameter;
  // The sizes first (a size distribution's were checked where it was read): a plan is drawn below.
  if (!spec.size_distribution && !(spec.diameter >= SceneLimits::min_diameter && spec.diameter <= SceneLimits::max_diameter)) {
    std::ostringstream e;
    e << "spheres of a diameter within [" << SceneLimits::min_diameter << ", " << SceneLimits::max_diameter
      << "] m ([particles] diameter is " << spec.diameter << " m)";
    t.fail(keys.region, e.str());
  }
  if (!spec.region.holds_sphere(0.5 * largest)) {
    std::ostringstream e;
    e << "a region that holds the largest sphere, " << largest << " m across";
    t.fail(keys.region, e.str());
  }
  if (!(most_spheres(spec, scene.material.density) < double(kMaxInsertedSpheres))) {
    t.fail(keys.count, "a stream of fewer than " + std::to_string(kMaxInsertedSpheres) +
                           " spheres in all (rate times the time from start to until)");
  }
  Insertion insertion{spec, plan_insertion(spec, scene.material.density, scene.seed)};
  // Events are counted in a double: their number must stay far below 2^53.
  if (!insertion.plan.due.empty() && !((insertion.plan.due.back() - spec.start) / spec.every < 1e12)) {
    t.fail(keys.every, "an interval of at least 1e-12 of the stream's duration (s between insertion events)");
  }
  const BatchLoad load = largest_batch(spec, insertion.plan);
  const auto crowded = [&](const std::string& why) {
    std::ostringstream e;
    e << "a stream whose batches fit its region: every " << spec.every << " s up to " << load.largest_batch
      << " spheres fall due, " << load.solid_fraction << " of the region's volume, and " << why
      << "; lower the rate, insert more often (" << keys.every << "), or enlarge the region";
    t.fail(keys.rate, e.str());
  };
  // One sphere at a time always fits a region that holds it (checked above).
  if (load.largest_batch > 1 && load.solid_fraction > kMaxBatchFraction) {
    std::ostringstream why;
    why << "random placement without overlap is limited to " << kMaxBatchFraction;
    crowded(why.str());
  }
  // A thin region jams below that bound (its centres lie in a slab: discs in a plane jam at 0.55 of
  // it): the largest batch is placed in the empty region as the run would place it.
  const std::size_t placed = placed_in_empty_region(spec, insertion.plan, load, scene.seed);
  if (placed < load.largest_batch) {
    crowded("only " + std::to_string(placed) + " of them could be placed in the empty region without overlap");
  }
  return insertion;
}

void read_insertion(TableReader t, Scene& scene) {
  if (!scene.fill) {
    t.fail("", "[particles] diameter (or size_distribution) too: the stream's spheres have [particles]'s sizes "
               "(give count = 0 for none at the start)");
  }
  InsertionSpec spec;
  spec.diameter = scene.fill->diameter;
  spec.size_distribution = scene.fill->size_distribution;
  const toml::table* region = t.subtable("region");
  if (!region) t.fail("region", "an inline table: { type = \"box\", min = [...], max = [...] } or { type = \"cylinder\", ... }");
  spec.region = read_region(TableReader(*region, t.name() + ".region", t.file()));
  spec.velocity = t.vector_or("velocity", "m/s, the spheres' velocity as they appear", Vec3::Zero());
  if (t.has("start")) spec.start = t.non_negative("start", "s, when the first sphere is due");

  const std::string rate_key = read_stream_rate(t, "rate", spec);

  if (t.has("count") == t.has("until")) t.fail("count", "one of count (spheres in all) or until (s, the last due time)");
  if (t.has("count")) {
    const std::int64_t count = t.integer("count", "a positive integer");
    if (count < 1 || std::uint64_t(count) >= kMaxInsertedSpheres) {
      t.fail("count", "a positive integer below " + std::to_string(kMaxInsertedSpheres));
    }
    spec.count = std::uint64_t(count);
  } else {
    spec.until = t.positive("until", "s, after which no sphere is due");
    if (!(*spec.until > spec.start)) t.fail("until", "after start");
  }

  if (t.has("every")) {
    spec.every = t.positive("every", "s between insertion events");
  } else {
    // LIGGGHTS's insert/stream rule: the next batch when the last has crossed the region.
    const double speed = spec.velocity.norm();
    if (!(speed > 0.0)) t.fail("every", "given (s between insertion events) when the stream's velocity is zero");
    spec.every = spec.region.extent_along(spec.velocity / speed) / speed;
  }
  t.finish();
  StreamKeys keys;
  keys.rate = rate_key;
  keys.count = spec.count ? "count" : "until";
  scene.insertion = planned_insertion(t, spec, scene, keys);
  // Nothing comes to rest before the last sphere has been placed.
  scene.rest_check_not_before = std::max(scene.rest_check_not_before, scene.insertion->last_event_time());
}

}  // namespace sandpile
