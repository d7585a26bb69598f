#include "cli/front_end.hpp"

#include <algorithm>
#include <climits>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "config/config.hpp"

namespace po = boost::program_options;

namespace demvp::cli {
namespace {

constexpr const char* kPositional = "positional-argument";


std::vector<std::string> long_names(const po::options_description& desc) {
  std::vector<std::string> v;
  for (const auto& o : desc.options())
    if (!o->long_name().empty() && o->long_name() != kPositional) v.push_back(o->long_name());
  return v;
}

std::string quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                        "_-+=.,:/@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A positional argument: what it most likely meant.
std::string positional_error(const Program& p, const po::options_description& desc, const std::string& arg) {
  std::string msg = "unexpected argument '" + echo_value(arg) + "': " + p.name + " takes options only";
  std::error_code ec;
  const bool file = std::filesystem::is_regular_file(arg, ec) || (arg.size() > 4 && arg.rfind(".ini") == arg.size() - 4);
  if (p.has_config && file) return msg + " (did you mean '--config " + echo_value(arg) + "'?)";
  const std::string bare = arg.substr(0, arg.find('='));
  const std::string near = nearest(bare, long_names(desc));
  if (!near.empty()) return msg + " (did you mean '--" + near + "'?)";
  return msg + "; see --help";
}

std::string option_error(const po::error& e, const po::options_description& desc) {
  const auto* unknown = dynamic_cast<const po::unknown_option*>(&e);
  if (!unknown) return std::string(e.what()) + "; see --help";
  const std::string name = unknown->get_option_name();
  std::string bare = name;
  bare.erase(0, bare.find_first_not_of('-'));
  bare = bare.substr(0, bare.find('='));
  std::string msg = "unknown option '" + echo_value(name) + "'";
  const std::string near = nearest(bare, long_names(desc));
  if (!near.empty()) msg += " (did you mean '--" + near + "'?)";
  return msg + "; see --help";
}

}  // namespace

std::string version_line(const std::string& program) {
  return program + " " + project_version() + " (git " + git_commit() + ")";
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const std::string& c : candidates) {
    const bool prefix = !word.empty() && c.compare(0, word.size(), word) == 0;
    const size_t d = prefix ? 0 : edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best_d <= std::max<size_t>(2, word.size() / 3) ? best : "";
}

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + quote(argv[i]);
  return s;
}

std::string help_text(const Program& p, const po::options_description& desc) {
  std::ostringstream o;
  o << "usage: " << p.name << (p.usage.empty() ? "" : " ") << p.usage << "\n\n" << p.purpose << "\n\n" << desc << "\n";
  if (!p.examples.empty()) {
    o << "examples:\n";
    for (const std::string& e : p.examples) o << "  " << e << "\n";
    o << "\n";
  }
  std::vector<std::pair<int, std::string>> codes = {
      {0, "done"},
      {1, "a run-time failure (a file that cannot be read or written, an internal error)"},
      {2, "a bad command line or input (an unknown option, key or value): nothing was run"}};
  for (const auto& c : p.exit_codes) {
    auto it = std::find_if(codes.begin(), codes.end(), [&](const auto& d) { return d.first == c.first; });
    if (it != codes.end()) it->second = c.second;
    else codes.push_back(c);
  }
  o << "exit codes:\n";
  for (const auto& [code, what] : codes) {
    const std::string n = code < 0 ? "128+N" : std::to_string(code);
    o << "  " << n << std::string(n.size() < 6 ? 6 - n.size() : 1, ' ') << what << "\n";
  }
  o << "\n" << version_line(p.name) << "\n";
  return o.str();
}

int run(const Program& p, po::options_description& desc, int argc, char** argv,
        const std::function<int(const po::variables_map&)>& body) {
  desc.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
  po::options_description all;
  all.add(desc).add_options()(kPositional, po::value<std::vector<std::string>>());
  po::positional_options_description pos;
  pos.add(kPositional, -1);
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    if (vm.count("help")) {
      std::cout << help_text(p, desc);
      return std::cout.flush() ? 0 : 1;
    }
    if (vm.count("version")) {
      std::cout << version_line(p.name) << "\n";
      return std::cout.flush() ? 0 : 1;
    }
    if (vm.count(kPositional))
      throw UsageError(positional_error(p, desc, vm[kPositional].as<std::vector<std::string>>().front()));
    po::notify(vm);
    return body(vm);
  } catch (const po::error& e) {
    std::cerr << p.name << ": " << option_error(e, desc) << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << p.name << ": " << e.what() << "\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << p.name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << p.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void note_stop_signal(int sig) { g_stop_signal = sig; }
}  // namespace

void catch_stop_signals() {
  std::signal(SIGINT, note_stop_signal);
  std::signal(SIGTERM, note_stop_signal);
}

int stop_signal() { return g_stop_signal; }

void ConfigOptions::add_to(boost::program_options::options_description& desc, const char* file_help) {
  namespace po = boost::program_options;
  desc.add_options()("config", po::value(&file), file_help)(
      "set", po::value(&sets)->composing(), "override section.key=value (repeatable)");
}

Config ConfigOptions::load(bool required) const {
  if (required && file.empty()) throw ConfigError("--config FILE is required");
  Config cfg = file.empty() ? Config{} : load_config_file(file);
  for (const std::string& s : sets) apply_override(cfg, s);
  return cfg;
}

Config ConfigOptions::load_checked(bool required) const {
  Config cfg = load(required);
  validate(cfg);
  return cfg;
}

}  // namespace demvp::cli
