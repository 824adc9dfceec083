#include "kleg/core/input/yaml_screen.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

#include "kleg/core/input/error.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/input/utf8.h"

namespace kleg {
namespace {

/// Lines count from 1; a value given on the command line has none.
int lineOf(const YAML::Mark& mark, bool lines) { return !lines ? 0 : mark.is_null() ? 1 : mark.line + 1; }

std::string byteText(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", byte);
  return text;
}

/// Follows the events of the parse with the dotted key of each node, in
/// ConfigNode's spelling ("robot.legs[1].name").
class Screen : public YAML::EventHandler {
 public:
  Screen(std::string source, std::string key, bool lines)
      : source_(std::move(source)), top_(std::move(key)), lines_(lines) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      fail(mark, top_, "a second YAML document starts here; kleg reads one (remove the '---')");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { advance(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { advance(); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    const bool is_key = !frames_.empty() && frames_.back().map && frames_.back().expecting_key;
    const std::size_t bad = invalidUtf8(value);
    if (bad != std::string::npos)
      fail(mark, is_key ? childKey(printableUtf8(value)) : nextKey(),
           std::string(is_key ? "the key" : "the value") + " is not UTF-8 text (byte " +
               byteText(static_cast<unsigned char>(value[bad])) + "); a scenario is UTF-8");
    if (is_key) frames_.back().name = value;
    advance();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    std::string key;            ///< of the mapping or list itself
    bool expecting_key = true;  ///< map: the next node is a key
    std::string name;           ///< map: the last key read
    std::size_t index = 0;      ///< list: the next entry
  };

  std::string childKey(const std::string& name) const {
    const std::string& parent = frames_.back().key;
    return parent.empty() ? name : parent + "." + name;
  }

  /// The key of the node that comes next.
  std::string nextKey() const {
    if (frames_.empty()) return top_;
    const Frame& f = frames_.back();
    if (!f.map) return f.key + "[" + std::to_string(f.index) + "]";
    return childKey(f.expecting_key ? "?" : printableUtf8(f.name));
  }

  void open(const YAML::Mark& mark, bool map) {
    const std::string key = nextKey();
    if (static_cast<int>(frames_.size()) >= limits::kYamlDepth)
      fail(mark, key, "nested more than " + std::to_string(limits::kYamlDepth) +
                          " levels deep (mappings and lists); a scenario needs 6");
    Frame frame;
    frame.map = map;
    frame.key = key;
    frames_.push_back(std::move(frame));
  }

  void close() {
    frames_.pop_back();
    advance();
  }

  /// A node is complete: the next one is the following key, value or entry.
  void advance() {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (f.map) {
      if (f.expecting_key && f.name.empty()) f.name = "?";  // a key that is not a plain name
      f.expecting_key = !f.expecting_key;
      if (f.expecting_key) f.name.clear();
    } else {
      ++f.index;
    }
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key, const std::string& message) const {
    throw InputError({source_, lineOf(mark, lines_)}, key, message);
  }

  std::string source_;
  std::string top_;
  bool lines_;
  std::vector<Frame> frames_;
  int documents_ = 0;
};

}  // namespace

void screenYaml(const std::string& text, const std::string& source, const std::string& key, bool lines) {
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    Screen screen(source, key, lines);
    while (parser.HandleNextDocument(screen)) {
    }
  } catch (const YAML::Exception& e) {
    throw InputError({source, lineOf(e.mark, lines)}, key, "not valid YAML: " + e.msg);
  }
  // Outside every value: in a comment, a tag or an anchor name.
  const std::size_t bad = invalidUtf8(text);
  if (bad != std::string::npos) {
    const int line = lines ? 1 + static_cast<int>(std::count(text.begin(), text.begin() + bad, '\n')) : 0;
    throw InputError({source, line}, key,
                     "not UTF-8 text (byte " + byteText(static_cast<unsigned char>(text[bad])) +
                         "); a scenario is UTF-8");
  }
}

}  // namespace kleg
