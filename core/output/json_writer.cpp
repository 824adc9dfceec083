#include "kleg/core/output/json_writer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace kleg {
namespace {

/// `text` quoted, with nlohmann's escapes and its refusal of text that is
/// not UTF-8; printable ASCII without a quote or backslash, which it writes
/// as it is (names, units, most messages), without building its document.
void appendQuoted(std::string& out, const std::string& text) {
  const bool plain =
      std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
  if (!plain) {
    out += nlohmann::json(text).dump();
    return;
  }
  out += '"';
  out += text;
  out += '"';
}

}  // namespace

void JsonWriter::newline(std::size_t depth) {
  if (compact_) return;
  text_ += '\n';
  text_.append(depth, ' ');
}

void JsonWriter::place() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (levels_.empty()) {
    if (!text_.empty()) throw std::logic_error("JsonWriter: a second value at the top");
    return;
  }
  Level& level = levels_.back();
  if (level.object) throw std::logic_error("JsonWriter: a member without a key");
  if (level.count++ > 0) text_ += ',';
  newline(levels_.size());
}

JsonWriter& JsonWriter::value(double number) {
  if (!std::isfinite(number)) return null();
  place();
  char buffer[64];  // nlohmann's own number buffer, and its shortest round-trip digits
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, number);
  text_.append(buffer, static_cast<std::size_t>(end - buffer));
  return *this;
}

JsonWriter& JsonWriter::value(int number) { return value(static_cast<long>(number)); }

JsonWriter& JsonWriter::value(long number) {
  place();
  char buffer[24];
  const char* end = std::to_chars(buffer, buffer + sizeof buffer, number).ptr;
  text_.append(buffer, static_cast<std::size_t>(end - buffer));
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  place();
  text_ += flag ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& text) {
  place();
  appendQuoted(text_, text);
  return *this;
}

JsonWriter& JsonWriter::null() {
  place();
  text_ += "null";
  return *this;
}

JsonWriter& JsonWriter::numbers(const double* first, std::size_t count) {
  beginArray();
  for (std::size_t i = 0; i < count; ++i) value(first[i]);
  return endArray();
}

JsonWriter& JsonWriter::numbers(const std::vector<int>& list) {
  beginArray();
  for (int number : list) value(number);
  return endArray();
}

JsonWriter& JsonWriter::beginArray() {
  place();
  text_ += '[';
  levels_.push_back(Level{});
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  if (levels_.empty() || levels_.back().object || after_key_) throw std::logic_error("JsonWriter: no array to end");
  close(']');
  return *this;
}

JsonWriter& JsonWriter::beginObject() {
  place();
  text_ += '{';
  Level object;
  object.object = true;
  levels_.push_back(std::move(object));
  return *this;
}

JsonWriter& JsonWriter::key(const std::string& name) {
  if (levels_.empty() || !levels_.back().object || after_key_)
    throw std::logic_error("JsonWriter: a key outside an object");
  Level& level = levels_.back();
  if (level.count++ > 0) text_ += ',';
  if (!level.members.empty() && !(level.members.back().key < name)) level.ordered = false;
  level.members.push_back({name, text_.size()});
  newline(levels_.size());
  appendQuoted(text_, name);
  text_ += compact_ ? ":" : ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  if (levels_.empty() || !levels_.back().object || after_key_) throw std::logic_error("JsonWriter: no object to end");
  Level& level = levels_.back();
  if (!level.ordered) {
    // Each member's text depends on its depth only: the members move whole.
    const std::vector<Member>& members = level.members;
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return members[a].key < members[b].key; });
    std::string sorted;
    sorted.reserve(text_.size() - members.front().begin);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t m = order[k];
      if (k > 0 && members[m].key == members[order[k - 1]].key)
        throw std::logic_error("JsonWriter: the key \"" + members[m].key + "\" twice");
      const std::size_t end = m + 1 < members.size() ? members[m + 1].begin - 1 : text_.size();  // before the comma
      if (k > 0) sorted += ',';
      sorted.append(text_, members[m].begin, end - members[m].begin);
    }
    text_.replace(members.front().begin, std::string::npos, sorted);
  }
  close('}');
  return *this;
}

void JsonWriter::close(char bracket) {
  const bool empty = levels_.back().count == 0;
  levels_.pop_back();
  if (!empty) newline(levels_.size());
  text_ += bracket;
}

std::string JsonWriter::finish() {
  if (!levels_.empty() || after_key_ || text_.empty()) throw std::logic_error("JsonWriter: the text is not complete");
  text_ += '\n';
  return std::move(text_);
}

}  // namespace kleg
