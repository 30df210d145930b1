// The `wvbi` command line: global options, every registered subcommand, and the error policy
// (bad input: the diagnostics and exit status 1; never an uncaught exception).

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "meshio/diagnostics.hpp"
#include "meshio/logging.hpp"
#include "workflows/version_report.hpp"

namespace wvbi::app {

int run_cli(int argc, char** argv, const workflows::pipeline::StageRegistry& stages) {
  // A file-size limit (ulimit -f) must make writes fail with EFBIG, reported like a full disk,
  // not kill the process half-way through publishing.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "wvbi: wind-vehicle-bridge interaction under skew winds.\n"
      "Reads beam FE models of bridges, computes their modal basis, generates skew wind fields\n"
      "and chains the stages in reproducible YAML pipelines. Units are SI throughout.\n"
      "Run `wvbi SUBCOMMAND --help` for the options of each subcommand.",
      "wvbi"};
  app.set_version_flag("--version", wvbi::workflows::version_report(),
                       "Print version, git revision and the library versions, then exit");
  int verbose = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "More output (repeat for more: -vv)");
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors; no progress bars");
  app.require_subcommand(0, 1);
  app.fallthrough();

  wvbi::app::CommandSet commands;
  commands.stages = &stages;
  for (auto add : wvbi::app::command_adders()) add(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  wvbi::logging::init(quiet ? -1 : verbose);

  if (!commands.selected) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  }
  try {
    return commands.selected();
  } catch (const wvbi::SourceError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wvbi: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace wvbi::app
