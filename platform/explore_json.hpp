// A minimal strict JSON reader for dem_explore: reads a report back into demvp::Json, so that a
// truncated or corrupted report is detected (parse error) and redone.
#pragma once

#include <string>

#include "json.hpp"

namespace demvp::explore {

// Parses the whole text (trailing whitespace only). Returns false with a message on any error.
bool parse_json(const std::string& text, Json& out, std::string& error);
bool read_json_file(const std::string& path, Json& out, std::string& error);

}  // namespace demvp::explore
