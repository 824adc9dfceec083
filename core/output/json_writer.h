#pragma once
/// JSON text written as it is produced, without a document in memory: the
/// text nlohmann::json's dump(1) gives for the same values, byte for byte
/// (one space of indent per level, numbers in its shortest round-trip form,
/// non-finite numbers as null, an object's members ordered by key), or, in
/// the compact layout, the text of dump(). solution.json and layout.json
/// are written by it; building the document first cost more than the rest
/// of the outputs together.

#include <string>
#include <vector>

namespace kleg {

class JsonWriter {
 public:
  enum class Layout {
    kIndented,  ///< dump(1): each value on a line of its own
    kCompact,   ///< dump(): no space, no newline
  };
  explicit JsonWriter(Layout layout = Layout::kIndented) : compact_(layout == Layout::kCompact) {}

  /// Values: in an array, or after key() in an object, or once at the top.
  JsonWriter& value(double number);  ///< null unless finite
  JsonWriter& value(int number);
  JsonWriter& value(long number);
  JsonWriter& value(bool flag);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& null();
  /// An array of numbers (null where not finite).
  JsonWriter& numbers(const double* first, std::size_t count);
  JsonWriter& numbers(const std::vector<double>& list) { return numbers(list.data(), list.size()); }
  /// An array of integers.
  JsonWriter& numbers(const std::vector<int>& list);

  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& beginObject();
  /// Members may come in any order: endObject() orders them by key.
  JsonWriter& key(const std::string& name);
  JsonWriter& endObject();

  /// The text, with the final newline of a file; every container closed.
  std::string finish();

 private:
  struct Member {
    std::string key;
    std::size_t begin;  ///< where its text starts (after the comma before it)
  };
  struct Level {
    bool object = false;
    int count = 0;  ///< values (members) so far
    bool ordered = true;
    std::vector<Member> members;
  };
  /// Before a value: the comma, newline and indent its place needs.
  void place();
  void newline(std::size_t depth);
  void close(char bracket);

  bool compact_;
  std::string text_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

}  // namespace kleg
