// The description's JSON Schema (draft-07), built into the library from
// schemas/animation.schema.json, and validation against it with valijson.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace fcd {

const std::string& animationSchemaText();

// Throws fcd::Error (DataInvalid) "file: /json/pointer: message" for the first violation.
void validateAgainstSchema(const nlohmann::json& doc, const std::string& file);

}  // namespace fcd
