#include "kleg/tools/schema/schema_check.h"

#include <rapidjson/document.h>
#include <rapidjson/error/en.h>
#include <rapidjson/pointer.h>
#include <rapidjson/schema.h>

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace kleg::schema {

const std::map<std::string, std::string>& schemaTexts();  // schema_texts.cpp, generated

namespace {

using rapidjson::Document;
using rapidjson::Pointer;
using rapidjson::Value;

/// A parsed schema, made once per name: parsing one takes longer than most
/// checks with it.
const rapidjson::SchemaDocument& compiledSchema(const std::string& name) {
  static std::mutex guard;
  static std::map<std::string, std::pair<std::unique_ptr<Document>, std::unique_ptr<rapidjson::SchemaDocument>>> made;
  const std::lock_guard<std::mutex> lock(guard);
  auto it = made.find(name);
  if (it == made.end()) {
    auto document = std::make_unique<Document>();
    document->Parse(schemaText(name).c_str());
    if (document->HasParseError()) throw std::logic_error("docs/schema/" + name + ".schema.json is not valid JSON");
    auto compiled = std::make_unique<rapidjson::SchemaDocument>(*document);
    it = made.emplace(name, std::make_pair(std::move(document), std::move(compiled))).first;
  }
  return *it->second.second;
}

/// "footholds[3].position" for the pointer /footholds/3/position into `document`.
std::string keyPath(const Pointer& pointer, const Value& document) {
  std::string path;
  const Value* at = &document;
  for (std::size_t i = 0; i < pointer.GetTokenCount(); ++i) {
    const Pointer::Token& token = pointer.GetTokens()[i];
    const std::string name(token.name, token.length);
    if (at && at->IsArray()) {
      path += "[" + name + "]";
      at = token.index < at->Size() ? &(*at)[static_cast<rapidjson::SizeType>(token.index)] : nullptr;
    } else {
      path += (path.empty() ? "" : ".") + name;
      const Value* next = nullptr;
      if (at && at->IsObject()) {
        const auto member = at->FindMember(name.c_str());
        if (member != at->MemberEnd()) next = &member->value;
      }
      at = next;
    }
  }
  return path;
}

std::string joined(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

/// What a value of the schema's "type" is, in words: "a number", "a string or null".
std::string typeWords(const Value& type) {
  static const std::map<std::string, std::string> words = {
      {"number", "a number"}, {"integer", "a whole number"}, {"string", "a string"}, {"boolean", "true or false"},
      {"array", "an array"},  {"object", "an object"},       {"null", "null"}};
  const auto word = [&](const Value& name) {
    const auto it = words.find(name.IsString() ? name.GetString() : "");
    return it == words.end() ? std::string("of another type") : it->second;
  };
  if (!type.IsArray()) return word(type);
  std::string text;
  for (rapidjson::SizeType i = 0; i < type.Size(); ++i) text += (i ? " or " : "") + word(type[i]);
  return text;
}

std::string numberText(const Value& value) {
  if (value.IsInt64()) return std::to_string(value.GetInt64());
  if (value.IsUint64()) return std::to_string(value.GetUint64());
  char text[32];
  std::snprintf(text, sizeof text, "%g", value.GetDouble());
  return text;
}

/// The fault the validator stopped at, with the key it concerns: for a
/// missing key or one the schema does not know, that key itself.
SchemaFault faultOf(const rapidjson::SchemaValidator& validator, const Value& schema_root, const Value& document) {
  const std::string keyword = validator.GetInvalidSchemaKeyword();
  const Pointer& at = validator.GetInvalidDocumentPointer();
  const std::string path = keyPath(at, document);
  const Value* schema = validator.GetInvalidSchemaPointer().Get(schema_root);
  const Value* value = at.Get(document);
  if (!schema || !value) return {path, "does not match the schema (" + keyword + ")"};
  if (keyword == "required" && value->IsObject()) {
    for (const Value& name : (*schema)["required"].GetArray())
      if (!value->HasMember(name)) return {joined(path, name.GetString()), "missing"};
  }
  if (keyword == "additionalProperties") {
    if (!value->IsObject()) return {path, "not a key the schema knows"};  // the pointer names the key itself
    const auto properties = schema->FindMember("properties");
    for (const auto& member : value->GetObject())
      if (properties == schema->MemberEnd() || !properties->value.HasMember(member.name))
        return {joined(path, member.name.GetString()), "not a key the schema knows"};
  }
  if (keyword == "type") return {path, "must be " + typeWords((*schema)["type"])};
  if (keyword == "enum") {
    std::string names;
    for (const Value& name : (*schema)["enum"].GetArray())
      names += (names.empty() ? "" : ", ") + std::string(name.IsString() ? name.GetString() : "?");
    return {path, "must be one of " + names};
  }
  if (keyword == "minItems" || keyword == "maxItems") {
    const bool fixed = schema->HasMember("minItems") && schema->HasMember("maxItems") &&
                       (*schema)["minItems"] == (*schema)["maxItems"];
    const std::string count = numberText((*schema)[keyword.c_str()]);
    return {path, fixed                   ? "expected an array of " + count
                  : keyword == "minItems" ? "expected at least " + count + " items"
                                          : "expected at most " + count + " items"};
  }
  if (keyword == "minimum") {
    const bool exclusive = schema->HasMember("exclusiveMinimum") && (*schema)["exclusiveMinimum"].IsTrue();
    return {path, std::string("must be ") + (exclusive ? "above " : "at least ") + numberText((*schema)["minimum"])};
  }
  return {path, "does not match the schema (" + keyword + ")"};
}

}  // namespace

const std::string& schemaText(const std::string& name) {
  const auto it = schemaTexts().find(name);
  if (it == schemaTexts().end()) throw std::invalid_argument("no schema named " + name);
  return it->second;
}

std::optional<SchemaFault> checkAgainstSchema(const std::string& name, const std::string& json_text) {
  const rapidjson::SchemaDocument& compiled = compiledSchema(name);
  Document document;
  document.Parse<rapidjson::kParseIterativeFlag>(json_text.c_str(), json_text.size());
  if (document.HasParseError())
    return SchemaFault{"", std::string("not valid JSON: ") + rapidjson::GetParseError_En(document.GetParseError())};
  rapidjson::SchemaValidator validator(compiled);
  if (document.Accept(validator)) return std::nullopt;
  Document schema_root;
  schema_root.Parse(schemaText(name).c_str());
  return faultOf(validator, schema_root, document);
}

}  // namespace kleg::schema
