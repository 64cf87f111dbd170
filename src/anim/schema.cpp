#include "anim/schema.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "anim/schema_messages.h"
#include "anim/schema_text.h"  // generated: kAnimationSchema
#include "core/error.h"

namespace fcd {

const std::string& animationSchemaText() {
  static const std::string text(kAnimationSchema);
  return text;
}

namespace {

const nlohmann::json& schemaDocument() {
  static const nlohmann::json doc = nlohmann::json::parse(animationSchemaText());
  return doc;
}

const valijson::Schema& compiledSchema() {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    const nlohmann::json& doc = schemaDocument();
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    parser.populateSchema(adapter, *s);
    return s;
  }();
  return *schema;
}

// valijson's context is {"<root>", "[channels]", "[0]", ...}: make it JSON pointer tokens.
std::vector<std::string> tokensOf(const std::vector<std::string>& context) {
  std::vector<std::string> tokens;
  for (const std::string& part : context) {
    if (part == "<root>") continue;
    std::string token = part;
    if (token.size() >= 2 && token.front() == '[' && token.back() == ']')
      token = token.substr(1, token.size() - 2);
    if (token.size() >= 2 && token.front() == '"' && token.back() == '"')
      token = token.substr(1, token.size() - 2);
    tokens.push_back(token);
  }
  return tokens;
}

std::string pointerOf(const std::vector<std::string>& tokens) {
  std::string pointer;
  for (const std::string& token : tokens) pointer += "/" + token;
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
  const std::vector<std::string> tokens = tokensOf(best.context);
  fail(ErrorKind::DataInvalid, file + ": " + pointerOf(tokens),
       schemaMessage(schemaDocument(), doc, tokens, best.description));
}

}  // namespace fcd
