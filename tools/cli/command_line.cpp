// run_command_line: the CLI11 application with every subcommand, parsed and run once.

// GCC 12 reports a false -Wnull-dereference inside CLI11's string splitting once it is
// inlined here (a bare `CLI::App` with one flag is enough to trigger it).
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include "command_line.hpp"

#include <algorithm>
#include <exception>
#include <memory>

#include <CLI/CLI.hpp>

#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"

namespace texgen::cli {

namespace {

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

/// The application with its global flags bound to `global` and every subcommand.
std::unique_ptr<CLI::App> make_application(GlobalOptions& global) {
  auto app = std::make_unique<CLI::App>(
      "texgen: procedural and synthesized texture sets (colour, height, normal, "
      "displacement maps)");
  app->set_version_flag("--version", std::string("texgen ") + TEXGEN_VERSION);
  app->add_flag("-q,--quiet", global.quiet, "No progress output on stderr");
  app->add_option("--threads", global.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app->add_option("--max-memory", global.max_memory_text,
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
  app->require_subcommand(1);
  app->fallthrough();

  register_solid(*app, global);
  register_mesh(*app, global);
  register_rd(*app, global);
  register_synth(*app, global);
  register_preview(*app, global);
  register_bench(*app, global);
  register_batch(*app, global);
  register_stitch(*app, global);
  return app;
}

}  // namespace

std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  std::replace(message.begin(), message.end(), '\r', ' ');
  return message;
}

std::vector<std::string> subcommand_names() {
  GlobalOptions global;
  const std::unique_ptr<CLI::App> app = make_application(global);
  std::vector<std::string> names;
  for (const CLI::App* subcommand : app->get_subcommands({})) {
    names.push_back(subcommand->get_name());
  }
  return names;
}

std::vector<GlobalFlag> global_flags() {
  GlobalOptions global;
  const std::unique_ptr<CLI::App> app = make_application(global);
  std::vector<GlobalFlag> flags;
  for (const CLI::Option* option : app->get_options()) {
    const bool takes_value = option->get_expected_min() > 0;  // flags expect no value
    for (const std::string& name : option->get_snames()) flags.push_back({"-" + name, takes_value});
    for (const std::string& name : option->get_lnames()) {
      flags.push_back({"--" + name, takes_value});
    }
  }
  return flags;
}

CommandOutcome run_command_line(const std::vector<std::string>& arguments,
                                const GlobalOptions& defaults) {
  GlobalOptions global = defaults;
  global.command_line = {defaults.command_line.empty() ? "texgen" : defaults.command_line.front()};
  global.command_line.insert(global.command_line.end(), arguments.begin(), arguments.end());
  try {
    const std::unique_ptr<CLI::App> app = make_application(global);
    std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
    try {
      app->parse(reversed);  // CLI11 takes a vector in reverse order
    } catch (const CLI::CallForHelp& e) {
      return {app->exit(e), ""};
    } catch (const CLI::CallForAllHelp& e) {
      return {app->exit(e), ""};
    } catch (const CLI::CallForVersion& e) {
      return {app->exit(e), ""};
    } catch (const CLI::ParseError& e) {
      return {e.get_exit_code() == 0 ? 2 : e.get_exit_code(), parse_error_message(*app, e)};
    }
  } catch (const std::exception& e) {
    return {1, one_line(e.what())};
  }
  return {};
}

}  // namespace texgen::cli
