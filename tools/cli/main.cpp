// texgen: the command-line program. Parses the global flags, dispatches to subcommands,
// and turns every failure into one line `texgen: <what> (<why>)` with a non-zero exit.

#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "global_options.hpp"

int main(int argc, char** argv) {
  using namespace texgen::cli;
  GlobalOptions global;
  CLI::App app{
      "texgen: procedural and synthesized texture sets (colour, height, normal, "
      "displacement maps)"};
  app.set_version_flag("--version", std::string("texgen ") + TEXGEN_VERSION);
  app.add_flag("-q,--quiet", global.quiet, "No progress output on stderr");
  app.add_option("--threads", global.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.require_subcommand(1);
  app.fallthrough();

  register_solid(app, global);
  register_mesh(app, global);
  register_bench(app, global);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "texgen: " << e.what() << " (see texgen --help)\n";
    return e.get_exit_code() == 0 ? 2 : e.get_exit_code();
  } catch (const std::exception& e) {
    std::cerr << "texgen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
