// `sandpile network`: the normal-force network of a frame as sticks (CSV), whole or a slab.
#include <fstream>
#include <iostream>
#include <memory>

#include "analysis/force_network.hpp"
#include "cli/commands.hpp"
#include "cli/frame_source.hpp"

namespace sandpile::cli {

void add_network_command(CLI::App& app) {
  struct Arguments {
    FrameSource source;
    std::string slab_axis;
    double slab_centre = 0.0, slab_depth = 0.0;
    bool whole_container = false;
    std::string out;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* network = app.add_subcommand("network", "normal-force network of a frame, one stick per contact (CSV)");
  args->source.add_options(*network);
  network->add_option("--slab-axis", args->slab_axis, "cut a slab normal to x (side view), y or z")
      ->check(CLI::IsMember({"x", "y", "z"}));
  network->add_option("--slab-centre", args->slab_centre, "slab centre along its axis (m)")->capture_default_str();
  network->add_option("--slab-depth", args->slab_depth, "slab depth (m)");
  network->add_flag("--all", args->whole_container, "every contact, not only those of the heap on the plate");
  network->add_option("--out", args->out, "write the CSV here instead of standard output");
  network->callback([args] {
    run_reporting_errors([&] {
      args->source.require_run_contacts("network");
      const Frame frame = args->source.load();
      std::optional<PlateGeometry> plate;
      if (!args->whole_container) plate = args->source.plate_geometry();
      std::optional<Slab> slab;
      if (!args->slab_axis.empty()) {
        if (!(args->slab_depth > 0.0)) throw std::runtime_error("--slab-depth: give a positive depth with --slab-axis");
        slab = Slab{args->slab_axis == "x" ? 0 : args->slab_axis == "y" ? 1 : 2, args->slab_centre, args->slab_depth};
      }
      const ForceNetwork n = force_network(frame, plate, slab);
      std::ostringstream csv;
      csv << "a,b,to_wall,x_from,y_from,z_from,x_to,y_to,z_to,normal_force_N,tangential_force_N,rolling_resistance_Nm\n";
      for (const ForceStick& s : n.sticks) {
        csv << s.a << "," << s.b << "," << int(s.to_wall) << "," << s.from.x() << "," << s.from.y() << ","
            << s.from.z() << "," << s.to.x() << "," << s.to.y() << "," << s.to.z() << "," << s.normal_force
            << "," << s.tangential_force << "," << s.rolling_resistance << "\n";
      }
      if (args->out.empty()) std::cout << csv.str();
      else if (!(std::ofstream(args->out) << csv.str())) throw std::runtime_error(args->out + ": cannot write");
      std::cerr << n.sticks.size() << " contacts, mean normal force " << n.mean_normal_force << " N, max "
                << n.max_normal_force << " N\n";
    });
  });
}

}  // namespace sandpile::cli
