// JSON as text for the outputs: bytes of a string that are not UTF-8 (a title typed in another
// encoding) are written as U+FFFD rather than aborting the run after its states are written.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace macrocrash {

inline std::string json_text(const nlohmann::json& j, int indent = 2) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace macrocrash
