// `sandpile vtk` (ParaView files for every frame, with .pvd collections) and `sandpile render`
// (an off-screen PNG of the heap or of its force network).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "analysis/formats/dump_reader.hpp"
#include "analysis/formats/run_file_reader.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"
#include "sim/scene/scene_parser.hpp"
#include "viz/renderer.hpp"
#include "viz/vtk_files.hpp"

namespace sandpile::cli {
namespace {

std::vector<Wall> walls_of(const FrameSource& source) {
  if (!source.scene.empty()) return load_scene(source.scene).walls;
  if (source.is_run_file()) {
    if (const auto scene = read_run_scene(source.input())) return scene->walls;
  }
  return {};
}

std::string numbered(const std::string& stem, std::size_t k) {
  std::ostringstream s;
  s << stem << "_" << std::setw(4) << std::setfill('0') << k << ".vtp";
  return s.str();
}

}  // namespace

void add_viz_commands(CLI::App& app) {
  struct VtkArguments {
    FrameSource source;
    std::string out = "vtk";
  };
  auto v = std::make_shared<VtkArguments>();
  CLI::App* vtk = app.add_subcommand("vtk", "VTK files for ParaView: particles, force network, walls, .pvd per series");
  v->source.add_options(*vtk);
  vtk->add_option("--out", v->out, "output directory (created)")->capture_default_str();
  vtk->callback([v] {
    run_reporting_errors([&] {
      std::filesystem::create_directories(v->out);
      const std::vector<Wall> walls = walls_of(v->source);
      const std::vector<Frame> series = v->source.load_series();
      const std::size_t frames = series.size();
      std::vector<PvdEntry> particles, network, wall_series;
      for (std::size_t k = 0; k < frames; ++k) {
        const Frame& f = series[k];
        // Dumps carry timesteps, not times: their series is indexed by step.
        const double t = v->source.is_run_file() ? f.time : double(f.step);
        write_particles_vtp(f, std::filesystem::path(v->out) / numbered("particles", k));
        particles.push_back({t, numbered("particles", k)});
        write_network_vtp(force_network(f, std::nullopt, std::nullopt), std::filesystem::path(v->out) / numbered("network", k));
        network.push_back({t, numbered("network", k)});
        if (!walls.empty()) {
          Vec3 centre = Vec3::Zero();
          for (const Vec3& x : f.position) centre += x / double(f.size());
          write_walls_vtp(walls, f.time, centre, 0.5, std::filesystem::path(v->out) / numbered("walls", k));
          wall_series.push_back({t, numbered("walls", k)});
        }
      }
      write_pvd(particles, std::filesystem::path(v->out) / "particles.pvd");
      write_pvd(network, std::filesystem::path(v->out) / "network.pvd");
      if (!wall_series.empty()) write_pvd(wall_series, std::filesystem::path(v->out) / "walls.pvd");
      std::cout << "wrote " << frames << " frames to " << v->out << "/ (particles.pvd, network.pvd"
                << (wall_series.empty() ? "" : ", walls.pvd") << ")\n";
    });
  });

  struct RenderArguments {
    FrameSource source;
    std::string out = "heap.png";
    std::string what = "heap";
    std::vector<int> size;
    std::string slab_axis;
    double slab_centre = 0.0, slab_depth = 0.0;
    RenderOptions options;
  };
  auto r = std::make_shared<RenderArguments>();
  CLI::App* render = app.add_subcommand("render", "off-screen PNG of the heap or its force network (no display needed)");
  r->source.add_options(*render);
  render->add_option("--out", r->out, "PNG file")->capture_default_str();
  render->add_option("--what", r->what, "heap or network")->check(CLI::IsMember({"heap", "network"}))->capture_default_str();
  render->add_option("--view", r->options.view, "front, side, top or iso")->capture_default_str();
  render->add_option("--color-by", r->options.color_by, "heap colour field: speed, height, id, contact_count")->capture_default_str();
  render->add_option("--colormap", r->options.colormap, "viridis, coolwarm or grey")->capture_default_str();
  render->add_option("--size", r->size, "width height in pixels")->expected(2);
  render->add_flag("!--no-color-bar", r->options.color_bar, "leave out the colour bar");
  render->add_option("--tube-scale", r->options.tube_radius_per_newton, "network tube radius per newton (m/N; default: 0.2 d for the strongest contact)");
  render->add_option("--slab-axis", r->slab_axis, "network: a slab normal to x (side view), y or z")->check(CLI::IsMember({"x", "y", "z"}));
  render->add_option("--slab-centre", r->slab_centre, "slab centre (m)");
  render->add_option("--slab-depth", r->slab_depth, "slab depth (m)");
  render->callback([r] {
    run_reporting_errors([&] {
      if (!r->size.empty()) {
        r->options.width = r->size[0];
        r->options.height = r->size[1];
      }
      const auto start = std::chrono::steady_clock::now();
      const Frame f = r->source.load();
      if (r->what == "heap") {
        render_heap(f, walls_of(r->source), r->options, r->out);
      } else {
        std::optional<Slab> slab;
        if (!r->slab_axis.empty()) slab = Slab{r->slab_axis == "x" ? 0 : r->slab_axis == "y" ? 1 : 2, r->slab_centre, r->slab_depth};
        std::optional<PlateGeometry> plate;
        try {
          plate = r->source.plate_geometry();
        } catch (const std::exception&) {
          // Without a plate the whole container's network is drawn.
        }
        if (plate) r->options.diameter = typical_diameter(f, *plate);
        render_network(force_network(f, plate, slab), r->options, r->out);
      }
      std::cout << "wrote " << r->out << " (" << r->options.width << "x" << r->options.height << ") in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    });
  });
}

}  // namespace sandpile::cli
