#pragma once
/// The JSON Schemas of kleg's outputs (docs/schema/*.schema.json, built into
/// the program) and a check of a document against one of them.

#include <optional>
#include <string>

namespace kleg::schema {

/// Where a document breaks its schema: the key, as a path such as
/// "footholds[3].position" ("" for the whole document), and what is wrong.
struct SchemaFault {
  std::string key;
  std::string message;
};

/// The text of the schema docs/schema/NAME.schema.json: NAME is "solution",
/// "mpc" or "sweep_row"; throws std::invalid_argument for any other.
const std::string& schemaText(const std::string& name);

/// Checks JSON text against the schema NAME; nothing when it matches, else
/// the first fault found. Text that is not JSON is a fault of the whole
/// document.
std::optional<SchemaFault> checkAgainstSchema(const std::string& name, const std::string& json_text);

}  // namespace kleg::schema
