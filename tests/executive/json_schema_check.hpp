#pragma once

// A validator for the subset of JSON Schema (2020-12) that the repository's schemas use
// (docs/*.schema.json): type, enum, const, properties, required, additionalProperties (false
// or a schema), items, prefixItems, minItems, maxItems, oneOf, and $ref to "#/$defs/NAME".
// Any other keyword throws, so that a schema never relies on a rule this checker skips.

#include <set>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace pabt::testing {

namespace detail {

inline bool has_type(const nlohmann::json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  throw std::invalid_argument("schema: unknown type " + t);
}

}  // namespace detail

/// The first way `value` breaks `schema` ("/path: message"), or empty when it is valid. `root`
/// is the document `$ref`s resolve in.
inline std::string schema_error(const nlohmann::json& schema, const nlohmann::json& value,
                                const nlohmann::json& root, const std::string& path = "") {
  static const std::set<std::string> known = {
      "$schema", "title",       "description", "$defs",    "type",
      "enum",    "const",       "properties",  "required", "additionalProperties",
      "items",   "prefixItems", "minItems",    "maxItems", "oneOf",
      "$ref"};
  for (const auto& [key, unused] : schema.items()) {
    if (known.count(key) == 0) throw std::invalid_argument("schema: unsupported keyword " + key);
  }
  const std::string at = path.empty() ? "/" : path;
  if (schema.contains("$ref")) {
    const std::string ref = schema["$ref"];
    const std::string prefix = "#/$defs/";
    if (ref.rfind(prefix, 0) != 0) throw std::invalid_argument("schema: unsupported $ref " + ref);
    return schema_error(root.at("$defs").at(ref.substr(prefix.size())), value, root, path);
  }
  if (schema.contains("type")) {
    const nlohmann::json& t = schema["type"];
    bool ok = false;
    if (t.is_string()) ok = detail::has_type(value, t);
    for (const auto& one : t.is_array() ? t : nlohmann::json::array())
      ok = ok || detail::has_type(value, one);
    if (!ok) return at + ": " + value.dump().substr(0, 60) + " is not of type " + t.dump();
  }
  if (schema.contains("const") && value != schema["const"]) {
    return at + ": " + value.dump().substr(0, 60) + " is not " + schema["const"].dump();
  }
  if (schema.contains("enum")) {
    bool ok = false;
    for (const auto& e : schema["enum"])
      ok = ok || value == e;
    if (!ok)
      return at + ": " + value.dump().substr(0, 60) + " is not one of " + schema["enum"].dump();
  }
  if (schema.contains("oneOf")) {
    std::size_t valid = 0;
    std::string errors;
    for (const auto& branch : schema["oneOf"]) {
      const std::string e = schema_error(branch, value, root, path);
      if (e.empty()) {
        ++valid;
      } else if (branch.contains("properties") && branch["properties"].contains("type") &&
                 value.is_object() && value.contains("type") &&
                 branch["properties"]["type"].value("const", nlohmann::json()) == value["type"]) {
        errors = e;  // the branch of the line's own type says best what is wrong
      }
    }
    if (valid != 1) {
      return errors.empty() ? at + ": matches " + std::to_string(valid) + " of the oneOf branches"
                            : errors;
    }
  }
  if (value.is_object()) {
    for (const auto& r : schema.value("required", nlohmann::json::array())) {
      if (!value.contains(r.get<std::string>())) return at + ": missing " + r.get<std::string>();
    }
    const nlohmann::json props = schema.value("properties", nlohmann::json::object());
    for (const auto& [key, v] : value.items()) {
      if (props.contains(key)) {
        if (auto e = schema_error(props[key], v, root, path + "/" + key); !e.empty()) return e;
      } else if (schema.contains("additionalProperties")) {
        const nlohmann::json& extra = schema["additionalProperties"];
        if (extra.is_boolean() && !extra.get<bool>()) return at + ": unexpected field " + key;
        if (extra.is_object()) {
          if (auto e = schema_error(extra, v, root, path + "/" + key); !e.empty()) return e;
        }
      }
    }
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) {
      return at + ": fewer than " + schema["minItems"].dump() + " items";
    }
    if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<std::size_t>()) {
      return at + ": more than " + schema["maxItems"].dump() + " items";
    }
    const nlohmann::json prefix = schema.value("prefixItems", nlohmann::json::array());
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string p = path + "/" + std::to_string(i);
      if (i < prefix.size()) {
        if (auto e = schema_error(prefix[i], value[i], root, p); !e.empty()) return e;
      } else if (schema.contains("items")) {
        if (auto e = schema_error(schema["items"], value[i], root, p); !e.empty()) return e;
      }
    }
  }
  return {};
}

}  // namespace pabt::testing
