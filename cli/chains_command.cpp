// `sandpile chains`: the force chains of a frame's contact network after Peters et al. (2005)
// (analysis/network/force_chains.hpp), as JSON, and as VTK polylines for ParaView on request.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/chains_report.hpp"
#include "cli/commands.hpp"
#include "cli/region_option.hpp"
#include "cli/frame_source.hpp"
#include "viz/vtk_files.hpp"

namespace sandpile::cli {
namespace {

struct ChainsArguments {
  FrameSource source;
  ChainsOptions options;
  std::string out, vtp;
};

void run_chains(ChainsArguments& args) {
  args.source.require_run_contacts("force chains");
  const ChainsReport report = chains_report(args.source, args.source.load(), args.options);
  if (!args.vtp.empty()) write_chains_vtp(report.chains, args.vtp);
  const std::string text = report.json.dump(2) + "\n";
  if (args.out.empty()) std::cout << text;
  else if (!(std::ofstream(args.out) << text)) throw std::runtime_error(args.out + ": cannot write");
}

}  // namespace

void add_chains_command(CLI::App& app) {
  auto args = std::make_shared<ChainsArguments>();
  CLI::App* command = app.add_subcommand(
      "chains", "force chains of a frame's contacts after Peters et al. 2005: paths of highly stressed particles along "
                "their major principal stress (JSON; VTK polylines with --vtp; docs/NETWORK.md)");
  args->source.add_options(*command);
  add_region_option(*command, args->options.region);
  command->add_option("--max-angle", args->options.chain.max_angle_degrees,
                      "a link's branch lies within this angle of both particles' major principal direction (degrees)")
      ->capture_default_str();
  command->add_option("--min-length", args->options.chain.min_length, "a chain has at least this many particles")
      ->capture_default_str()->check(CLI::Range(2, 1000000));
  command->add_option("--out", args->out, "write the JSON here instead of standard output");
  command->add_option("--vtp", args->vtp, "also write the chains as VTK polylines (.vtp) here");
  command->callback([args] { run_reporting_errors([&] { run_chains(*args); }); });
}

}  // namespace sandpile::cli
