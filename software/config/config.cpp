// Placeholder until the key table lands.
#include "config/config.hpp"
namespace demvp {
Config load_config_file(const std::string& path) { Config c; c.source = path; return c; }
Config parse_config_text(const std::string&, const std::string& name) { Config c; c.source = name; return c; }
void apply_override(Config&, const std::string&) {}
void validate(const Config&) {}
std::string print_config(const Config&) { return ""; }
std::string config_reference_markdown() { return ""; }
}  // namespace demvp
