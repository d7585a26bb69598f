// The command-line front end every executable shares (the apps in platform/apps, the benchmarks
// in bench/, the tools in software/tools): one convention for all of them.
//   --help      usage line, what the program does, its options, examples and exit codes (exit 0)
//   --version   the program, the project's version and the git commit it was built from (exit 0)
//   a positional argument is refused (with "did you mean '--config FILE'?" when it names a file)
//   an unknown option is refused with the nearest known one
//   exit codes: 0 done, 1 a run-time failure, 2 a bad command line or input (nothing was run),
//   and what each program adds (dem_platform: 3 under --strict, 128 + N after signal N)
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <boost/program_options.hpp>

#include "config/config.hpp"

namespace demvp::cli {

// An error of the command line or of the input it names: one line on stderr, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Program {
  std::string name;     // e.g. "dem_platform"
  std::string usage;    // after the name: "[--config FILE] [--set SECTION.KEY=VALUE]... [OPTION]..."
  std::string purpose;  // what the program does (a paragraph, lines of at most 100 characters)
  std::vector<std::string> examples;                     // whole command lines
  std::vector<std::pair<int, std::string>> exit_codes;   // beyond 0, 1 and 2
  bool has_config = true;  // a positional argument naming a file suggests --config
};

const char* project_version();  // CMakeLists.txt's project(VERSION)
const char* git_commit();       // the commit built, "-dirty" when the tree differed, or "unknown"
// "dem_platform 0.1 (git COMMIT)"
std::string version_line(const std::string& program);

// The closest of the candidates to word (edit distance; a candidate word starts counts as 0),
// or "" when none is within max(2, |word| / 3) edits.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

// The command line as one shell-quoted string.
std::string command_line(int argc, char** argv);

// The help text (what --help prints).
std::string help_text(const Program& p, const boost::program_options::options_description& desc);

// --config FILE and --set SECTION.KEY=VALUE (repeatable), the same two options in every program
// that runs a configuration (docs/configuration.md).
struct ConfigOptions {
  std::string file;
  std::vector<std::string> sets;
  // Adds both to desc; `file_help` says what the file is to this program.
  void add_to(boost::program_options::options_description& desc,
              const char* file_help = "initialisation file (INI); defaults if omitted");
  // The file's configuration (the defaults without one, refused when `required`), then every
  // --set in the order given. Throws ConfigError.
  Config load(bool required = false) const;
  // load(), then the cross-key checks (validate).
  Config load_checked(bool required = false) const;
};

// From the call on, SIGINT and SIGTERM only note the signal: the program stops at its next step
// boundary, says how far it got and exits 128 + N.
void catch_stop_signals();
int stop_signal();  // the signal noted, 0 for none

// The whole front end: adds --help and --version to desc, parses argv, prints the help or the
// version (exit 0), refuses positional arguments and unknown options, stores and notifies the
// variables, and runs body with them. body's exceptions become exit codes: UsageError, the
// configuration's ConfigError and the parser's errors 2 ("NAME: message"), any other
// std::exception 1 ("NAME: error: message").
int run(const Program& p, boost::program_options::options_description& desc, int argc, char** argv,
        const std::function<int(const boost::program_options::variables_map&)>& body);

}  // namespace demvp::cli
