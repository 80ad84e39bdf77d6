// texgen: the command-line program. Parses the global flags, dispatches to subcommands,
// and turns every failure into one line `texgen: <what> (<why>)` with a non-zero exit.

// GCC 12 reports a false -Wnull-dereference inside CLI11's string splitting once it is
// inlined here (a bare `CLI::App` with one flag is enough to trigger it).
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "global_options.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"

namespace {

/// Errors are printed on one line, whatever the message holds.
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  std::replace(message.begin(), message.end(), '\r', ' ');
  return message;
}

/// "texgen solid --help" when the error happened inside `texgen solid`, else "texgen --help".
std::string help_hint(const CLI::App& app) {
  std::string command = "texgen";
  const CLI::App* current = &app;
  while (!current->get_subcommands().empty()) {
    current = current->get_subcommands().front();
    command += " " + current->get_name();
  }
  return command + " --help";
}

/// CLI11 reports a mistyped subcommand as "A subcommand is required"; name it instead.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error) {
  if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr && app.get_subcommands().empty() &&
      !app.remaining().empty()) {
    std::string valid;
    for (const CLI::App* subcommand : app.get_subcommands({})) {
      valid += (valid.empty() ? "" : ", ") + subcommand->get_name();
    }
    return "unknown subcommand '" + app.remaining().front() + "' (valid: " + valid + "; see " +
           help_hint(app) + ")";
  }
  return one_line(error.what()) + " (see " + help_hint(app) + ")";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace texgen::cli;
  // Past a file size limit (ulimit -f) a write fails with EFBIG and is reported like any other
  // failed write, instead of the signal killing the program with its files half-written.
  ::signal(SIGXFSZ, SIG_IGN);
  GlobalOptions global;
  for (int i = 0; i < argc; ++i) {
    global.command_line.emplace_back(argv[i] != nullptr ? argv[i] : "");
  }
  CLI::App app{
      "texgen: procedural and synthesized texture sets (colour, height, normal, "
      "displacement maps)"};
  app.set_version_flag("--version", std::string("texgen ") + TEXGEN_VERSION);
  app.add_flag("-q,--quiet", global.quiet, "No progress output on stderr");
  app.add_option("--threads", global.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.add_option("--max-memory", global.max_memory_text,
                 "Refuse work whose estimated peak memory exceeds SIZE (e.g. 2G, 512M; "
                 "K/M/G/T are powers of 1024; default: no limit)")
      ->type_name("SIZE")
      ->check([](const std::string& text) {
        try {
          texgen::core::parse_memory_size(text);
        } catch (const texgen::core::Error& e) {
          return std::string(e.what());
        }
        return std::string();
      });
  app.require_subcommand(1);
  app.fallthrough();

  register_solid(app, global);
  register_mesh(app, global);
  register_rd(app, global);
  register_synth(app, global);
  register_preview(app, global);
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
    std::cerr << "texgen: " << parse_error_message(app, e) << "\n";
    return e.get_exit_code() == 0 ? 2 : e.get_exit_code();
  } catch (const std::exception& e) {
    std::cerr << "texgen: " << one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}
