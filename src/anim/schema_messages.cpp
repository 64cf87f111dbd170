#include "anim/schema_messages.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>

#include "core/nearest.h"

namespace fcd {

using nlohmann::json;

namespace {

// A schema node with its $ref followed, and the definition's name when there was one.
struct Node {
  const json* schema;
  std::string definition;
};

Node resolve(const json& root, const json& node) {
  Node n{&node, ""};
  for (int hops = 0; hops < 8 && n.schema->is_object() && n.schema->contains("$ref"); ++hops) {
    const std::string ref = (*n.schema)["$ref"].get<std::string>();
    const std::string prefix = "#/definitions/";
    if (ref.rfind(prefix, 0) != 0) break;
    const std::string name = ref.substr(prefix.size());
    if (!root.contains("definitions") || !root["definitions"].contains(name)) break;
    n = {&root["definitions"][name], name};
  }
  return n;
}

std::string joinOr(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? " or " : ", ";
    text += items[i];
  }
  return text;
}

std::string joinComma(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  return text;
}

std::string inQuotes(const std::string& s) {
  return json(s).dump();
}

std::string article(const std::string& noun) {
  return (!noun.empty() && std::string("aeiouAEIOU").find(noun[0]) != std::string::npos ? "an "
                                                                                        : "a ") +
         noun;
}

std::string typeNoun(const std::string& type) {
  if (type == "integer") return "an integer";
  if (type == "object") return "an object";
  if (type == "array") return "an array";
  return article(type);
}

// What the value is, as a user would say it: a string ("90"), an array, true.
std::string describeValue(const json& value) {
  switch (value.type()) {
    case json::value_t::string: {
      std::string text = value.get<std::string>();
      if (text.size() > 40) text = text.substr(0, 40) + "...";
      return "a string (" + inQuotes(text) + ")";
    }
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::null:
      return "null";
    case json::value_t::number_float:
      return "the number " + value.dump();
    default:
      return "the integer " + value.dump();
  }
}

bool hasType(const json& value, const std::string& type) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "integer")
    return value.is_number_integer() ||
           (value.is_number_float() && std::isfinite(value.get<double>()) &&
            std::trunc(value.get<double>()) == value.get<double>());  // no cast: it may not fit
  if (type == "number") return value.is_number();
  if (type == "boolean") return value.is_boolean();
  if (type == "null") return value.is_null();
  return true;
}

std::vector<std::string> propertyNames(const json& node) {
  std::vector<std::string> names;
  if (node.contains("properties"))
    for (const auto& [key, _] : node["properties"].items())
      if (key != "$schema") names.push_back(key);
  return names;
}

std::string unknownKey(const std::string& key, const std::vector<std::string>& allowed) {
  std::string text = "unknown key " + inQuotes(key);
  if (const auto near = nearestName(key, allowed))
    text += "; did you mean " + inQuotes(*near) + "?";
  std::vector<std::string> shown;
  for (const std::string& a : allowed) shown.push_back(inQuotes(a));
  return text + (text.back() == '?' ? " " : "; ") + "the keys here are " + joinComma(shown);
}

// The branches of a oneOf, resolved.
std::vector<Node> branches(const json& root, const json& node) {
  std::vector<Node> out;
  for (const json& b : node["oneOf"]) out.push_back(resolve(root, b));
  return out;
}

// The oneOf branch an object was meant to be: the one whose required keys it has, else the
// one sharing the most keys with it.
const json* chooseBranch(const json& root, const json& node, const json& value) {
  const json* best = nullptr;
  int best_score = -1;
  for (const Node& b : branches(root, node)) {
    int score = 0;
    if (value.is_object()) {
      for (const auto& [key, _] : value.items())
        if (b.schema->contains("properties") && (*b.schema)["properties"].contains(key)) ++score;
      bool all_required = b.schema->contains("required");
      if (all_required)
        for (const json& r : (*b.schema)["required"])
          all_required = all_required && value.contains(r.get<std::string>());
      if (all_required) score += 1000;
    }
    if (score > best_score) {
      best = b.schema;
      best_score = score;
    }
  }
  return best;
}

std::string enumMessage(const json& value, const json& choices, const std::string& name) {
  std::vector<std::string> strings;
  bool all_strings = true;
  for (const json& c : choices) {
    all_strings = all_strings && c.is_string();
    strings.push_back(c.is_string() ? c.get<std::string>() : c.dump());
  }
  const std::string shown = value.is_string() ? inQuotes(value.get<std::string>()) : value.dump();
  std::string text = shown + " is not " + article(name);
  if (value.is_string() && all_strings)
    if (const auto near = nearestName(value.get<std::string>(), strings))
      text += "; did you mean " + inQuotes(*near) + "?";
  std::vector<std::string> listed = strings;
  if (all_strings && strings.size() <= 8)
    for (std::string& s : listed) s = inQuotes(s);
  const std::string choices_text = all_strings ? describeChoices(strings) : joinOr(listed);
  return text + (text.back() == '?' ? " " : "; ") + name + " is " + choices_text;
}

std::string diagnose(const json& root, const json& raw_node, const json& value,
                     const std::string& name, const std::string& fallback) {
  const Node node = resolve(root, raw_node);
  const json& s = *node.schema;
  const std::string noun = !node.definition.empty() ? node.definition : name;
  if (s.contains("oneOf")) {
    if (!value.is_object()) {
      // A choice between an object and a word ("domain": "input"): a wrong word names the words.
      for (const Node& b : branches(root, s))
        if (b.schema->contains("enum") && value.is_string())
          return enumMessage(value, (*b.schema)["enum"], name);
      // A number where a curve goes (a constant time_curve or offset): show the curve for it.
      if (node.definition == "curve" && value.is_number())
        return "expected a curve, not " + describeValue(value) +
               "; a constant curve is {\"degree\": 1, \"values\": [" + value.dump() + ", " +
               value.dump() + "]}";
      return "expected an object, not " + describeValue(value);
    }
    std::vector<std::string> present, wanted, allowed;
    for (const Node& b : branches(root, s)) {
      bool has_all = b.schema->contains("required");
      std::vector<std::string> required;
      if (has_all)
        for (const json& r : (*b.schema)["required"]) {
          required.push_back(r.get<std::string>());
          has_all = has_all && value.contains(required.back());
        }
      for (const std::string& r : required) wanted.push_back(inQuotes(r));
      if (has_all && !required.empty()) present.push_back(inQuotes(required.front()));
      for (const std::string& p : propertyNames(*b.schema))
        if (std::find(allowed.begin(), allowed.end(), p) == allowed.end()) allowed.push_back(p);
    }
    if (present.size() > 1)
      return "has both " + joinComma({present.begin(), present.end() - 1}) + " and " +
             present.back() + "; " + article(noun) + " has exactly one of them";
    if (present.size() == 1)
      return diagnose(root, *chooseBranch(root, s, value), value, name, fallback);
    for (const auto& [key, _] : value.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        return unknownKey(key, allowed);
    return article(noun) + " needs one of " + joinOr(wanted);
  }
  if (s.contains("type") && s["type"].is_string() && !hasType(value, s["type"].get<std::string>()))
    return "expected " + typeNoun(s["type"].get<std::string>()) + ", not " + describeValue(value);
  if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), value) == s["enum"].end())
    return enumMessage(value, s["enum"], name);
  if (value.is_array() && s.contains("minItems") &&
      value.size() < s["minItems"].get<std::size_t>()) {
    const std::size_t n = s["minItems"].get<std::size_t>();
    return "expected at least " + std::to_string(n) + (n == 1 ? " entry" : " entries") + ", not " +
           (value.empty() ? std::string("an empty list") : std::to_string(value.size()));
  }
  if (value.is_object()) {
    const std::vector<std::string> allowed = propertyNames(s);
    if (s.value("additionalProperties", true) == false)
      for (const auto& [key, _] : value.items())
        if (!s["properties"].contains(key)) return unknownKey(key, allowed);
    if (s.contains("required"))
      for (const json& r : s["required"])
        if (!value.contains(r.get<std::string>())) {
          std::vector<std::string> required;
          for (const json& q : s["required"]) required.push_back(inQuotes(q.get<std::string>()));
          return "missing " + inQuotes(r.get<std::string>()) +
                 " (required here: " + joinComma(required) + ")";
        }
  }
  return fallback;
}

}  // namespace

namespace {

// The letters each position of |values| takes, when they all have one length and are every
// combination of those letters (T, S or R; x, y or z; u, v or w); otherwise nothing.
std::optional<std::vector<std::vector<char>>> productLetters(
    const std::vector<std::string>& values) {
  const std::size_t length = values.front().size();
  std::vector<std::vector<char>> letters(length);
  for (const std::string& v : values) {
    if (v.size() != length) return std::nullopt;
    for (std::size_t i = 0; i < length; ++i)
      if (std::find(letters[i].begin(), letters[i].end(), v[i]) == letters[i].end())
        letters[i].push_back(v[i]);
  }
  std::size_t combinations = 1;
  for (const auto& l : letters) combinations *= l.size();
  if (combinations != std::set<std::string>(values.begin(), values.end()).size())
    return std::nullopt;
  return letters;
}

// A product family read by position: fixed characters join the varying position after them
// (or, at the end, before them).
std::string describeProduct(const std::vector<std::vector<char>>& letters) {
  std::vector<std::string> groups;
  std::string pending;
  std::vector<std::pair<std::string, std::size_t>> parts;  // (prefix, varying position)
  for (std::size_t i = 0; i < letters.size(); ++i) {
    if (letters[i].size() == 1) {
      pending += letters[i][0];
      continue;
    }
    parts.push_back({pending, i});
    pending.clear();
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::vector<std::string> options;
    for (char c : letters[parts[k].second])
      options.push_back(parts[k].first + c + (k + 1 == parts.size() ? pending : ""));
    groups.push_back(joinOr(options));
  }
  std::string text;
  for (std::size_t k = 0; k < groups.size(); ++k) text += (k ? ", then " : "") + groups[k];
  return text;
}

}  // namespace

std::string describeChoices(const std::vector<std::string>& values) {
  std::vector<std::string> quoted_list;
  for (const std::string& v : values) quoted_list.push_back(inQuotes(v));
  if (values.size() <= 8) return joinOr(quoted_list);
  if (const auto letters = productLetters(values)) return describeProduct(*letters);
  // Otherwise families by first letter, in order; neighbouring families that are products over
  // the same letters after the first merge (T, S and R), the rest are listed.
  std::vector<std::vector<std::string>> families;
  for (const std::string& v : values) {
    if (families.empty() || families.back().front().front() != v.front()) families.emplace_back();
    families.back().push_back(v);
  }
  std::vector<std::vector<std::string>> merged;
  for (auto& f : families) {
    if (!merged.empty()) {
      std::vector<std::string> both = merged.back();
      both.insert(both.end(), f.begin(), f.end());
      const auto a = productLetters(merged.back()), b = productLetters(f);
      if (a && b && productLetters(both)) {
        merged.back() = std::move(both);
        continue;
      }
    }
    merged.push_back(std::move(f));
  }
  std::string text;
  for (const auto& f : merged) {
    const auto letters = productLetters(f);
    std::vector<std::string> quoted;
    for (const std::string& v : f) quoted.push_back(inQuotes(v));
    text += (text.empty() ? "" : "; or ") +
            (letters && f.size() > 1 ? describeProduct(*letters) : joinOr(quoted));
  }
  return text;
}

std::string schemaMessage(const json& schema, const json& doc, const std::vector<std::string>& path,
                          const std::string& fallback) {
  const json* node = &schema;
  const json* value = &doc;
  std::string name = "description";
  for (const std::string& token : path) {
    const json* s = resolve(schema, *node).schema;
    if (s->contains("oneOf")) s = chooseBranch(schema, *s, *value);
    if (value->is_object() && value->contains(token) && s->contains("properties") &&
        (*s)["properties"].contains(token)) {
      node = &(*s)["properties"][token];
      value = &(*value)[token];
      name = token;
    } else if (value->is_array() && s->contains("items") && !token.empty() &&
               std::all_of(token.begin(), token.end(),
                           [](unsigned char c) { return std::isdigit(c) != 0; }) &&
               std::stoul(token) < value->size()) {
      node = &(*s)["items"];
      value = &(*value)[std::stoul(token)];
    } else {
      return fallback;
    }
  }
  return diagnose(schema, *node, *value, name, fallback);
}

}  // namespace fcd
