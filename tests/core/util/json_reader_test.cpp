// The one strict JSON reader: every kind of problem has its code and names the field both ways.
#include "core/util/json_reader.hpp"

#include <gtest/gtest.h>

namespace aspectlab {
namespace {

using nlohmann::json;

JsonReadError error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const JsonReadError& e) { return e; }
  ADD_FAILURE() << "read without an error";
  return {"", "", "", "", ""};
}

const json kDoc = json::parse(R"({"name": "lab", "size": 3, "ratio": 0.5, "on": true,
  "arms": [{"name": "left", "a/b": 1}], "empty": null})");

TEST(JsonReader, ReadsTypedFieldsWithFallbacks) {
  const JsonReader r(kDoc, "doc.json");
  EXPECT_EQ(r.string("name"), "lab");
  EXPECT_EQ(r.integer("size", 0, 10), 3);
  EXPECT_EQ(r.number("ratio"), 0.5);
  EXPECT_TRUE(r.boolean("on"));
  EXPECT_EQ(r.string("colour", "red"), "red");  // absent: the fallback
  EXPECT_FALSE(r.has("empty"));                 // null counts as absent
  EXPECT_EQ(r.count("arms"), 1u);
  EXPECT_EQ(r.element("arms", 0).string("name"), "left");
}

TEST(JsonReader, EveryErrorHasItsCodeAndThePathBothWays) {
  const JsonReader r(kDoc, "doc.json");
  JsonReadError e = error_of([&] { r.string("missing"); });
  EXPECT_EQ(e.code(), "missing_field");
  EXPECT_STREQ(e.what(), "doc.json: missing: missing required field");

  e = error_of([&] { r.integer("ratio", 0, 10); });
  EXPECT_EQ(e.code(), "wrong_type");
  EXPECT_EQ(e.message(), "expected an integer, got number");

  e = error_of([&] { r.integer("size", 5, 10); });
  EXPECT_EQ(e.code(), "invalid_value");
  EXPECT_EQ(e.message(), "must be an integer in [5, 10], got 3");

  e = error_of([&] { r.number("name"); });
  EXPECT_EQ(e.message(), "expected a number, got the string \"lab\"");

  const JsonReader arm = r.element("arms", 0);
  e = error_of([&] { arm.invalid("must be at least 2", "a/b"); });
  EXPECT_EQ(e.path(), "arms[0].a/b");
  EXPECT_EQ(e.pointer(), "/arms/0/a~1b");  // RFC 6901 escapes '/'

  const json array = json::array();
  e = error_of([&] { JsonReader(array, "doc.json"); });
  EXPECT_EQ(e.code(), "wrong_type");
  EXPECT_EQ(e.path(), "");
}

TEST(JsonReader, AFieldNeverAskedAboutIsRefused) {
  const JsonReader r(kDoc, "doc.json");
  r.string("name");
  r.integer("size", 0, 10);
  const JsonReadError e = error_of([&] { r.done(); });
  EXPECT_EQ(e.code(), "unknown_field");
  EXPECT_EQ(e.path(), "arms");  // the first unread field, in key order
  // Asked about (even if absent or read with a fallback) is known.
  for (const char* f : {"ratio", "on", "arms", "empty"}) r.has(f);
  EXPECT_NO_THROW(r.done());
  // A map's keys are its fields.
  const json prior{{"x0", 0.5}, {"x1", 0.5}};
  const JsonReader map(prior, "prior");
  EXPECT_EQ(map.keys(), (std::vector<std::string>{"x0", "x1"}));
  EXPECT_NO_THROW(map.done());
}

TEST(JsonReader, IntegersMayBeWrittenWithAZeroFraction) {
  const json doc{{"n", 3.0}, {"big", 1e300}, {"half", 2.5}};
  const JsonReader r(doc, "doc");
  EXPECT_EQ(r.integer("n", 0, 5), 3);
  EXPECT_EQ(error_of([&] { r.integer("half", 0, 5); }).code(), "wrong_type");
  EXPECT_EQ(error_of([&] { r.integer("big", 0, 5); }).code(), "wrong_type");
}

}  // namespace
}  // namespace aspectlab
