// A schema violation in the description's own words: valijson says "Failed to match against
// any enum values"; this says which values the place accepts and which one was probably
// meant. Everything it names (keys, enum values, types) is read from the schema document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fcd {

// The message for the violation valijson found at |path| (JSON pointer tokens) in |doc|,
// validated against |schema|; |fallback| (valijson's own text) when the place's problem is
// none this knows how to word (a minimum, a pattern, an array's length).
std::string schemaMessage(const nlohmann::json& schema, const nlohmann::json& doc,
                          const std::vector<std::string>& path, const std::string& fallback);

// "T, S or R, then x, y or z, then (u), (v) or (w)" for the target names: a short
// description of a list of strings, or the list itself ("\"linear\" or \"step\"").
std::string describeChoices(const std::vector<std::string>& values);

}  // namespace fcd
