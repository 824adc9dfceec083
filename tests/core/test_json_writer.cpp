// JsonWriter writes what nlohmann::json's dump(1) writes for the same values,
// and in the compact layout what dump() writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kleg/core/output/json_writer.h"

namespace kleg {
namespace {

using nlohmann::json;

/// Writes `value` through the writer, members in the order given (which
/// nlohmann's map has sorted): `reverse` gives them backwards.
void write(JsonWriter& w, const json& value, bool reverse) {
  switch (value.type()) {
    case json::value_t::object: {
      w.beginObject();
      std::vector<std::pair<std::string, const json*>> members;
      for (const auto& [key, member] : value.items()) members.emplace_back(key, &member);
      if (reverse) std::reverse(members.begin(), members.end());
      for (const auto& [key, member] : members) {
        w.key(key);
        write(w, *member, reverse);
      }
      w.endObject();
      return;
    }
    case json::value_t::array:
      w.beginArray();
      for (const json& element : value) write(w, element, reverse);
      w.endArray();
      return;
    case json::value_t::string:
      w.value(value.get<std::string>());
      return;
    case json::value_t::boolean:
      w.value(value.get<bool>());
      return;
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      w.value(value.get<long>());
      return;
    case json::value_t::number_float:
      w.value(value.get<double>());
      return;
    default:
      w.null();
  }
}

std::string written(const json& value, bool reverse = false,
                    JsonWriter::Layout layout = JsonWriter::Layout::kIndented) {
  JsonWriter w(layout);
  write(w, value, reverse);
  return w.finish();
}

std::string compact(const json& value, bool reverse = false) {
  return written(value, reverse, JsonWriter::Layout::kCompact);
}

TEST(JsonWriter, WritesWhatNlohmannDumpsByteForByte) {
  const json document = {
      {"scenario", "trot \"quoted\" \\ tab\t newline\n é ü"},
      {"iterations", 12},
      {"negative", -7},
      {"converged", true},
      {"failed", false},
      {"nothing", nullptr},
      {"numbers", {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 1e-5, 1e-300, 6.02214076e23, -2.5, 123456789.0, 1e21, 5e-324}},
      {"empty_array", json::array()},
      {"empty_object", json::object()},
      {"nested", {{"b", {1, 2, {{"z", 1}, {"a", json::array()}}}}, {"a", {{"deeper", {{"x", 0.5}}}}}}},
      {"rows", {{1.5, 2.5}, json::array(), {true, nullptr}}},
  };
  EXPECT_EQ(written(document), document.dump(1) + "\n");
  EXPECT_EQ(written(document, true), document.dump(1) + "\n");
  EXPECT_EQ(compact(document), document.dump() + "\n");
  EXPECT_EQ(compact(document, true), document.dump() + "\n");
}

TEST(JsonWriter, WritesIntegerArraysAsNlohmannDoes) {
  const std::vector<int> list{0, -3, 2147483647, -2147483647 - 1, 12};
  for (const auto layout : {JsonWriter::Layout::kIndented, JsonWriter::Layout::kCompact}) {
    JsonWriter w(layout);
    w.beginObject().key("list").numbers(list).key("none").numbers(std::vector<int>{}).endObject();
    const json same = {{"list", list}, {"none", json::array()}};
    EXPECT_EQ(w.finish(), (layout == JsonWriter::Layout::kCompact ? same.dump() : same.dump(1)) + "\n");
  }
}

TEST(JsonWriter, WritesNonFiniteNumbersAsNull) {
  JsonWriter w;
  w.beginArray().value(std::numeric_limits<double>::quiet_NaN()).value(std::numeric_limits<double>::infinity());
  const double some[] = {-std::numeric_limits<double>::infinity(), 2.0};
  w.numbers(some, 2).endArray();
  const json same = {nullptr, nullptr, {nullptr, 2.0}};
  EXPECT_EQ(w.finish(), same.dump(1) + "\n");
}

TEST(JsonWriter, MatchesRandomDocuments) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> kind(0, 6), width(0, 5), letter('a', 'f');
  std::uniform_real_distribution<double> exponent(-12.0, 12.0);
  const std::function<json(int)> make = [&](int depth) -> json {
    switch (depth > 3 ? kind(random) % 4 : kind(random)) {
      case 0: return std::pow(10.0, exponent(random)) * (random() % 2 ? 1.0 : -1.0);
      case 1: return static_cast<int>(random() % 2001) - 1000;
      case 2: return random() % 2 == 0;
      case 3: return std::string(static_cast<std::size_t>(width(random)), static_cast<char>(letter(random)));
      case 4: {
        json a = json::array();
        for (int n = width(random); n > 0; --n) a.push_back(make(depth + 1));
        return a;
      }
      default: {
        json o = json::object();
        for (int n = width(random); n > 0; --n)
          o[std::string(1 + static_cast<std::size_t>(width(random)), static_cast<char>(letter(random)))] =
              make(depth + 1);
        return o;
      }
    }
  };
  for (int trial = 0; trial < 200; ++trial) {
    const json document = make(0);
    ASSERT_EQ(written(document, trial % 2 == 1), document.dump(1) + "\n") << "trial " << trial;
    ASSERT_EQ(compact(document, trial % 2 == 0), document.dump() + "\n") << "trial " << trial << ", compact";
  }
}

TEST(JsonWriter, RefusesWhatIsNotOneDocument) {
  {
    JsonWriter w;
    w.beginObject().key("a").value(1).key("a").value(2);
    EXPECT_THROW(w.endObject(), std::logic_error);  // a key twice
  }
  {
    JsonWriter w;
    w.beginObject();
    EXPECT_THROW(w.value(1), std::logic_error);  // a member without its key
  }
  {
    JsonWriter w;
    w.beginArray();
    EXPECT_THROW(w.key("a"), std::logic_error);
    EXPECT_THROW(w.endObject(), std::logic_error);
    EXPECT_THROW(w.finish(), std::logic_error);  // not closed
  }
  {
    JsonWriter w;
    w.value(1);
    EXPECT_THROW(w.value(2), std::logic_error);  // a second document
  }
}

}  // namespace
}  // namespace kleg
