/// The YAML reader's semantics: one document, tags, nesting, UTF-8, null
/// values, and `--set` overrides (aliases, empty key parts, several
/// documents, who is blamed).
#include <gtest/gtest.h>

#include <string>

#include "kleg/core/input/config_node.h"

namespace kleg::test {
namespace {

/// The error that `action` throws, or a failed expectation.
template <typename Action>
InputError errorOf(Action action) {
  try {
    action();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "", "");
}

ConfigNode load(const std::string& text) { return ConfigNode::loadString(text, "s.yaml"); }

TEST(ConfigNodeDocument, ASecondDocumentIsRefusedWhereItStarts) {
  const InputError e = errorOf([] { load("name: a\nrobot: {mass: 1}\n---\nname: b\n"); });
  EXPECT_EQ(e.where().file, "s.yaml");
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_NE(std::string(e.what()).find("document"), std::string::npos) << e.what();
}

TEST(ConfigNodeDocument, OneDocumentWithMarkersIsAccepted) {
  EXPECT_EQ(load("---\nname: a\n...\n")["name"].asText(), "a");
}

TEST(ConfigNodeTags, ATaggedStringIsText) {
  const ConfigNode root = load("mass: !!str 30\nother: !!float 30\n");
  const InputError e = errorOf([&] { (void)root["mass"].asNumber(); });
  EXPECT_EQ(e.key(), "mass");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(root["mass"].asText(), "30");
  EXPECT_EQ(root["other"].asNumber(), 30.0);
  EXPECT_THROW(load("flag: !!str true\n")["flag"].asBool(), InputError);
}

std::string nested(int depth) {
  const std::size_t n = static_cast<std::size_t>(depth);
  return "name: " + std::string(n, '[') + std::string(n, ']') + "\n";
}

TEST(ConfigNodeNesting, TooDeepIsRefusedNamingTheLimit) {
  // The root mapping is one level: 31 lists below it are the most.
  EXPECT_NO_THROW(load(nested(31)));
  const InputError e = errorOf([] { load("robot: {}\n" + nested(32)); });
  EXPECT_EQ(e.where().line, 2) << e.what();
  EXPECT_NE(std::string(e.what()).find("nested more than 32 levels"), std::string::npos) << e.what();
  EXPECT_EQ(e.key().rfind("name[0]", 0), 0u) << e.what();
}

TEST(ConfigNodeNesting, ThousandsOfLevelsAreRefusedTheSameWay) {
  const InputError e = errorOf([] { load(nested(100000)); });
  EXPECT_NE(std::string(e.what()).find("nested more than 32 levels"), std::string::npos) << e.what();
}

TEST(ConfigNodeUtf8, InvalidBytesInAValueNameTheirLineAndKey) {
  const InputError e =
      errorOf([] { load("robot:\n  legs:\n    - {name: LF}\n    - {name: \"R\xe9\"}\n"); });
  EXPECT_EQ(e.where().line, 4) << e.what();
  EXPECT_EQ(e.key(), "robot.legs[1].name") << e.what();
  EXPECT_NE(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
}

TEST(ConfigNodeUtf8, InvalidBytesInAKeyOrACommentAreRefused) {
  const InputError key = errorOf([] { load("robot:\n  ma\xffss: 1\n"); });
  EXPECT_EQ(key.where().line, 2) << key.what();
  const InputError comment = errorOf([] { load("name: a\n# caf\xe9\nrobot: {}\n"); });
  EXPECT_EQ(comment.where().line, 2) << comment.what();
  // Overlong encodings and surrogates are not UTF-8 either.
  EXPECT_THROW(load("name: \"\xc0\xaf\"\n"), InputError);
  EXPECT_THROW(load("name: \"\xed\xa0\x80\"\n"), InputError);
}

TEST(ConfigNodeUtf8, ValidTextIsAccepted) {
  EXPECT_EQ(load("name: \"caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\x98\x80\"\n")["name"].asText(),
            "caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\x98\x80");
}

TEST(ConfigNodeNull, ARequiredKeyWithoutAValueIsBlamedOnItsOwnLine) {
  const ConfigNode root = load("robot:\n  legs: []\n  mass:\n  nominal_height: 1\n");
  const InputError e = errorOf([&] { (void)root["robot"]["mass"]; });
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_EQ(e.key(), "robot.mass");
}

TEST(ConfigNodeNull, AnOptionalKeyWithoutAValueIsNotSilentlyTheDefault) {
  const ConfigNode root = load("environment:\n  gravity: 9.81\n  friction: ~\n");
  const InputError e = errorOf([&] { (void)root["environment"].number("friction", 0.7); });
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_EQ(e.key(), "environment.friction");
}

const char* const kAliasedLegs =
    "robot:\n"
    "  legs:\n"
    "    - &leg {nominal: [1, 1, 1], range: [1, 1, 1]}\n"
    "    - *leg\n"
    "    - *leg\n";

TEST(ConfigNodeOverride, SettingAnAliasedNodeChangesOnlyThatPlace) {
  ConfigNode root = load(kAliasedLegs);
  root.override("robot.legs.0.range", "[2, 2, 2]");
  const ConfigNode legs = root["robot"]["legs"];
  EXPECT_EQ(legs[0]["range"].asVector(3)[0], 2.0);
  EXPECT_EQ(legs[1]["range"].asVector(3)[0], 1.0);
  EXPECT_EQ(legs[2]["range"].asVector(3)[0], 1.0);
  root.override("robot.legs.2", "{nominal: [3, 3, 3], range: [3, 3, 3]}");
  EXPECT_EQ(legs[1]["nominal"].asVector(3)[0], 1.0);
  EXPECT_EQ(root["robot"]["legs"][2]["nominal"].asVector(3)[0], 3.0);
}

TEST(ConfigNodeOverride, SettingBelowAnAliasedMappingLeavesTheAliasAlone) {
  ConfigNode root = load("a: &x {b: {c: 1}}\nd: *x\n");
  root.override("a.b.c", "2");
  EXPECT_EQ(root["a"]["b"]["c"].asNumber(), 2.0);
  EXPECT_EQ(root["d"]["b"]["c"].asNumber(), 1.0);
}

TEST(ConfigNodeOverride, WhatASetDidNotChangeKeepsItsLine) {
  ConfigNode root = load(kAliasedLegs);
  root.override("robot.legs.0.range", "[2, 2, 2]");
  const InputError e = errorOf([&] { (void)root["robot"]["legs"][0]["name"]; });
  EXPECT_EQ(e.where().file, "s.yaml");
  EXPECT_EQ(e.where().line, 3) << e.what();
  const InputError top = errorOf([&] { (void)root["task"]; });
  EXPECT_EQ(top.where().line, 1) << top.what();
}

TEST(ConfigNodeOverride, AnEmptyKeyPartIsRefused) {
  for (const char* key : {"robot.mass.", ".robot.mass", "robot..mass", "", "."}) {
    SCOPED_TRACE(key);
    ConfigNode root = load("robot: {mass: 1}\n");
    const InputError e = errorOf([&] { root.override(key, "1"); });
    EXPECT_EQ(e.where().file, std::string("--set ") + key) << e.what();
  }
}

TEST(ConfigNodeOverride, AValueOfSeveralDocumentsIsRefused) {
  ConfigNode root = load("robot: {mass: 1}\n");
  const InputError e = errorOf([&] { root.override("robot.mass", "2\n---\n3"); });
  EXPECT_EQ(e.where().file, "--set robot.mass") << e.what();
  EXPECT_NE(std::string(e.what()).find("document"), std::string::npos) << e.what();
  EXPECT_THROW(root.override("robot.mass", "\"\xff\""), InputError);
}

TEST(ConfigNodeOverride, AValueOverOneMebibyteIsRefused) {
  ConfigNode root = load("robot: {mass: 1}\n");
  const InputError e = errorOf([&] { root.override("name", std::string((1 << 20) + 1, 'a')); });
  EXPECT_EQ(e.where().file, "--set name") << e.what();
  EXPECT_NE(std::string(e.what()).find("1048576"), std::string::npos) << e.what();
  root.override("name", std::string(1 << 20, 'a'));
  EXPECT_EQ(root["name"].asText().size(), 1u << 20);
}

TEST(ConfigNodeOverride, AnUnknownKeyFromTheCommandLineIsBlamedOnIt) {
  ConfigNode root = load("robot: {mass: 1}\n");
  root.override("robot.masss", "2");
  const InputError e = errorOf([&] { root["robot"].allowOnly({"mass"}); });
  EXPECT_EQ(e.where().file, "--set robot.masss") << e.what();
  EXPECT_EQ(e.key(), "robot.masss");
}

TEST(ConfigNodeOverride, ErrorsInsideASetValueAreBlamedOnIt) {
  ConfigNode root = load("robot: {mass: 1}\n");
  root.override("robot", "{mass: 1, mass: 2}");
  const InputError e = errorOf([&] { root["robot"].allowOnly({"mass"}); });
  EXPECT_EQ(e.where().file, "--set robot") << e.what();
}

}  // namespace
}  // namespace kleg::test
