// read_batch_jobs: JSON array lines, checked for form, subcommand and output clashes.

#include "batch_jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <system_error>

#include <nlohmann/json.hpp>

namespace texgen::cli {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// The value of -o/--output (also "-o=X", "-oX", "--output=X"), the last one if given twice.
std::optional<std::string> output_argument(const std::vector<std::string>& arguments) {
  std::optional<std::string> output;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if ((argument == "-o" || argument == "--output") && i + 1 < arguments.size()) {
      output = arguments[++i];
    } else if (argument.rfind("--output=", 0) == 0) {
      output = argument.substr(9);
    } else if (argument.rfind("-o=", 0) == 0) {
      output = argument.substr(3);
    } else if (argument.size() > 2 && argument.rfind("-o", 0) == 0) {
      output = argument.substr(2);  // "-oDIR", as CLI11 reads short options
    }
  }
  return output;
}

/// Parses one line into `job.arguments`, or sets `job.error`.
void parse_job_line(const std::string& text, const std::vector<std::string>& subcommands,
                    BatchJob& job) {
  const std::string where = "job line " + std::to_string(job.line);
  nlohmann::json line;
  try {
    line = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    job.error = where + " is not JSON (" + std::string(e.what()) +
                "); each line is a JSON array of one subcommand's arguments, e.g. "
                "[\"solid\", \"granite\", \"-o\", \"out/granite\"]";
    return;
  }
  if (!line.is_array() || line.empty() ||
      !std::all_of(line.begin(), line.end(),
                   [](const nlohmann::json& a) { return a.is_string(); })) {
    job.error = where + " is " + line.dump().substr(0, 80) +
                ", not a non-empty JSON array of strings (e.g. [\"solid\", \"granite\", \"-o\", "
                "\"out/granite\"])";
    return;
  }
  for (const nlohmann::json& argument : line) job.arguments.push_back(argument.get<std::string>());
  const std::string& subcommand = job.arguments.front();
  if (subcommand == "batch") {
    job.error = where + " runs `batch`; a job is one subcommand (" + joined(subcommands) + ")";
  } else if (std::find(subcommands.begin(), subcommands.end(), subcommand) == subcommands.end()) {
    job.error = where + " starts with '" + subcommand +
                "', not a subcommand (valid: " + joined(subcommands) + ")";
  }
  job.output = output_argument(job.arguments);
}

}  // namespace

std::vector<BatchJob> read_batch_jobs(std::istream& input,
                                      const std::vector<std::string>& subcommands) {
  std::vector<std::string> runnable;
  std::copy_if(subcommands.begin(), subcommands.end(), std::back_inserter(runnable),
               [](const std::string& name) { return name != "batch"; });
  std::vector<BatchJob> jobs;
  std::string text;
  for (int line = 1; std::getline(input, text); ++line) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    BatchJob job;
    job.line = line;
    parse_job_line(text, runnable, job);
    jobs.push_back(std::move(job));
  }
  // Two jobs writing the same output would overwrite each other's files: refuse both.
  std::map<std::filesystem::path, int> first_line_of_output;
  for (BatchJob& job : jobs) {
    // An empty -o is the subcommand's to refuse ("no output folder"); it clashes with nothing.
    if (!job.output || job.output->empty() || !job.error.empty()) continue;
    std::error_code error;
    std::filesystem::path key = std::filesystem::absolute(*job.output, error).lexically_normal();
    if (error) continue;
    if (key.has_parent_path() && key.filename().empty()) key = key.parent_path();  // "a/" = "a"
    const auto [slot, inserted] = first_line_of_output.emplace(key, job.line);
    if (!inserted) {
      job.error = "job line " + std::to_string(job.line) + " writes into " + *job.output +
                  ", as job line " + std::to_string(slot->second) +
                  " does; give each job its own output (-o)";
    }
  }
  return jobs;
}

}  // namespace texgen::cli
