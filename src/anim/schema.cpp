#include "anim/schema.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "anim/schema_text.h"  // generated: kAnimationSchema
#include "core/error.h"

namespace fcd {

const std::string& animationSchemaText() {
  static const std::string text(kAnimationSchema);
  return text;
}

namespace {

const valijson::Schema& compiledSchema() {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    const nlohmann::json doc = nlohmann::json::parse(animationSchemaText());
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    parser.populateSchema(adapter, *s);
    return s;
  }();
  return *schema;
}

// valijson's context is {"<root>", "[channels]", "[0]", ...}: make it a JSON pointer.
std::string pointerOf(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& part : context) {
    if (part == "<root>") continue;
    std::string token = part;
    if (token.size() >= 2 && token.front() == '[' && token.back() == ']')
      token = token.substr(1, token.size() - 2);
    if (token.size() >= 2 && token.front() == '"' && token.back() == '"')
      token = token.substr(1, token.size() - 2);
    pointer += "/" + token;
  }
  return pointer.empty() ? "/" : pointer;
}

}  // namespace

void validateAgainstSchema(const nlohmann::json& doc, const std::string& file) {
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter adapter(doc);
  if (validator.validate(compiledSchema(), adapter, &results)) return;
  // The deepest error names the place most precisely; ties keep the first reported.
  valijson::ValidationResults::Error error, best;
  bool have = false;
  while (results.popError(error)) {
    if (!have || error.context.size() > best.context.size()) best = error;
    have = true;
  }
  fail(ErrorKind::DataInvalid, file + ": " + pointerOf(best.context), best.description);
}

}  // namespace fcd
