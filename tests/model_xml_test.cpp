// The loader: every real model loads with the counts its README gives, exports
// round-trip exactly, and bad input is refused with a located message.
#include <gtest/gtest.h>

#include "soda/model_xml.hpp"
#include "soda/utf8.hpp"
#include "test_support.hpp"

namespace soda {
namespace {

// A minimal valid file, edited by the refusal tests below.
constexpr std::string_view tiny = R"(<?xml version="1.0"?>
<object id="ConstructorApplication#1" type="com.sodaplay.soda.constructor2.ConstructorApplication">
  <field name="model">
    <object id="Model#1" type="com.sodaplay.soda.constructor2.model.Model">
      <field name="friction"><double>0.05</double></field>
      <field name="gravity"><double>0.3</double></field>
      <field name="name"><string>tiny</string></field>
      <field name="nodes">
        <list class="java.util.Vector">
          <object id="Mass#1" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="vx"><double>0.0</double></field>
            <field name="vy"><double>0.0</double></field>
            <field name="x"><double>10.0</double></field>
            <field name="y"><double>0.0</double></field>
          </object>
          <object id="Mass#2" type="com.sodaplay.soda.constructor2.model.Mass">
            <field name="x"><double>60.0</double></field>
            <field name="y"><double>0.0</double></field>
          </object>
          <object id="Node#1" type="com.sodaplay.soda.constructor2.model.Node">
            <field name="x"><double>5.0</double></field>
            <field name="y"><double>5.0</double></field>
          </object>
        </list>
      </field>
      <field name="springs">
        <list class="java.util.Vector">
          <object id="Spring#1" type="com.sodaplay.soda.constructor2.model.Spring">
            <field name="a"><ref refid="Mass#1" /></field>
            <field name="b"><ref refid="Mass#2" /></field>
            <field name="restLength"><double>50.0</double></field>
          </object>
          <object id="Muscle#1" type="com.sodaplay.soda.constructor2.model.Muscle">
            <field name="a"><ref refid="Mass#2" /></field>
            <field name="amplitude"><double>0.5</double></field>
            <field name="b"><ref refid="Mass#1" /></field>
            <field name="phase"><double>0.25</double></field>
            <field name="restLength"><double>50.0</double></field>
          </object>
        </list>
      </field>
      <field name="springyness"><double>0.2</double></field>
      <field name="wave">
        <object id="Wave#1" type="com.sodaplay.soda.constructor2.model.Wave">
          <field name="amplitude"><double>0.5</double></field>
          <field name="direction"><string>reverse</string></field>
          <field name="phase"><double>0.1</double></field>
          <field name="speed"><double>0.01</double></field>
        </object>
      </field>
    </object>
  </field>
</object>
)";

std::string edit(std::string_view from, std::string_view to) {
  std::string s(tiny);
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  return s;
}

// The refusal's full text, or "" when the file was accepted.
std::string refusal(std::string_view xml, const model_limits& limits = default_limits) {
  auto m = load_model(xml, limits);
  return m ? "" : m.error().to_string();
}

TEST(ModelXml, LoadsTheTinyModel) {
  auto m = load_model(tiny);
  ASSERT_TRUE(m) << m.error().to_string();
  EXPECT_EQ(m->name, "tiny");
  ASSERT_EQ(m->masses.size(), 2u);
  EXPECT_EQ(m->masses[1].x, 60.0);
  ASSERT_EQ(m->springs.size(), 1u);
  ASSERT_EQ(m->muscles.size(), 1u);
  EXPECT_EQ(m->muscles[0].a, 1);
  EXPECT_EQ(m->muscles[0].phase, 0.25);
  ASSERT_EQ(m->nodes.size(), 1u);
  EXPECT_EQ(m->wave_.direction, "reverse");
  EXPECT_EQ(m->springyness, 0.2);
}

TEST(ModelXml, ExportRoundTripsTheTinyModel) {
  auto m = load_model(tiny);
  ASSERT_TRUE(m);
  auto again = load_model(export_model(*m));
  ASSERT_TRUE(again) << again.error().to_string();
  EXPECT_EQ(*again, *m);
}

TEST(ModelXml, AllRealModelsLoadWithTheirDocumentedCounts) {
  SODA_REQUIRE_SHARED_MODELS();
  struct expected_counts {
    const char* name;
    std::size_t masses, springs, muscles;
  };
  const expected_counts table[] = {
      {"KeniF_triangle", 3, 2, 1}, {"beast", 37, 72, 3},          {"car", 136, 320, 32},
      {"carefulslug", 60, 172, 13}, {"climber", 88, 200, 48},     {"daintywalker", 10, 14, 8},
      {"horizontal_line", 2, 1, 0}, {"monster_truck", 61, 139, 40}, {"ramp", 3, 3, 0},
      {"robot", 37, 61, 16},        {"roller", 74, 192, 8},       {"treader", 65, 182, 96},
      {"vertical_line", 2, 1, 0},   {"wheel", 16, 32, 8},
  };
  ASSERT_EQ(test::shared_model_names().size(), std::size(table));
  for (const auto& t : table) {
    const model m = test::shared_model(t.name);
    EXPECT_EQ(m.masses.size(), t.masses) << t.name;
    EXPECT_EQ(m.springs.size(), t.springs) << t.name;
    EXPECT_EQ(m.muscles.size(), t.muscles) << t.name;
  }
  EXPECT_EQ(test::shared_model("treader").nodes.size(), 6u);
  EXPECT_EQ(test::shared_model("ramp").friction, 1.0);
  EXPECT_EQ(test::shared_model("daintywalker").masses[0].vx, 0.3672382051191659);
}

TEST(ModelXml, ExportRoundTripsEveryRealModel) {
  SODA_REQUIRE_SHARED_MODELS();
  for (const auto& name : test::shared_model_names()) {
    auto m = load_model(test::read_file(test::shared_models_dir() / (name + ".xml")));
    ASSERT_TRUE(m) << name;
    auto again = load_model(export_model(*m));
    ASSERT_TRUE(again) << name << ": " << again.error().to_string();
    EXPECT_EQ(*again, *m) << name;
    EXPECT_EQ(export_model(*again), export_model(*m)) << name;
  }
}

TEST(ModelXml, RefusesTheDownloadedHtmlPage) {
  SODA_REQUIRE_SHARED_MODELS();
  const auto text = test::read_file(test::shared_models_dir() / "invalid" / "downloaded-html-page.xml");
  const std::string why = refusal(text);
  EXPECT_NE(why.find("HTML web page, not a SodaConstructor model"), std::string::npos) << why;
}

TEST(ModelXml, RefusesWithLocatedMessages) {
  struct refusal_case {
    std::string xml;
    std::string expected;  // a part of the message
  };
  const refusal_case cases[] = {
      {"", "not well-formed XML"},
      {"<a><b></a>", "line 1: not well-formed XML"},
      {"<object id=\"x\" type=\"java.lang.String\"/>", "not a SodaConstructor model"},
      {edit("<ref refid=\"Mass#2\" />", "<ref refid=\"Mass#9\" />"), "Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist"},
      {edit("<ref refid=\"Mass#2\" />", "<ref refid=\"Node#1\" />"), "refers to Node#1, a fixed point"},
      {edit("<ref refid=\"Mass#2\" />", "<ref refid=\"Mass#1\" />"), "Spring#1 (line 28): both ends are the same mass"},
      {edit("id=\"Mass#2\"", "id=\"Mass#1\""), "duplicate id Mass#1"},
      {edit("id=\"Muscle#1\"", "id=\"Muscle#0\""), "unexpected object 'Muscle#0'"},
      {edit("<double>60.0</double>", "<double>NaN</double>"), "Mass#2 (line 17): x is not finite"},
      {edit("<double>60.0</double>", "<double>sixty</double>"), "x is not a number: 'sixty'"},
      {edit("<double>60.0</double>", "<double>1e300</double>"), "x = "},
      {edit("<field name=\"friction\"><double>0.05</double></field>", ""), "Model (line 4): missing field 'friction'"},
      {edit("<double>0.05</double>", "<double>1.5</double>"), "friction = 1.500000 is outside the allowed range"},
      {edit("<field name=\"restLength\"><double>50.0</double></field>\n          </object>\n          <object id=\"Muscle#1\"", "</object>\n          <object id=\"Muscle#1\""), "Spring#1 (line 28): missing field 'restLength'"},
      {edit("<field name=\"restLength\"><double>50.0</double></field>", "<field name=\"restLength\"><double>-1</double></field>"), "restLength = -1.000000 is outside"},
      {edit("<field name=\"speed\"><double>0.01</double></field>", ""), "Wave#1 (line 44): missing field 'speed'"},
  };
  for (const auto& c : cases) {
    const std::string why = refusal(c.xml);
    EXPECT_NE(why.find(c.expected), std::string::npos) << "got: " << why << "\nwanted: " << c.expected;
  }
}

// Text is UTF-8: raw bytes that are not are refused before parsing, with the
// line; character references that spell what UTF-8 cannot (surrogates,
// beyond U+10FFFF) are refused where they are read. Every message is itself
// well-formed, quoting bad bytes as \xNN.
TEST(ModelXml, RefusesTextThatIsNotUtf8) {
  struct refusal_case {
    std::string xml;
    std::string expected;
  };
  const refusal_case cases[] = {
      {edit("<string>tiny</string>", "<string>caf\xe9</string>"),
       "line 7: the file is not valid UTF-8 text (byte 0xe9 at offset "},
      {edit("<string>tiny</string>", "<string>\xc0\xaf</string>"), "line 7: the file is not valid UTF-8"},
      {edit("<string>tiny</string>", "<string>\xed\xa0\x80</string>"), "line 7: the file is not valid UTF-8"},
      {edit("id=\"Mass#2\"", "id=\"Mass#\xff\""), "line 16: the file is not valid UTF-8"},
      {edit("<string>tiny</string>", "<string>&#xD800;</string>"), "line 7: the name is not valid UTF-8"},
      {edit("<string>tiny</string>", "<string>&#x110000;</string>"), "line 7: the name is not valid UTF-8"},
      {edit("id=\"Mass#2\"", "id=\"Mass#&#xDFFF;\""), "line 16: the object's id is not valid UTF-8"},
      {edit("<ref refid=\"Mass#2\" />", "<ref refid=\"Mass&#xD800;\" />"), "the refid is not valid UTF-8"},
  };
  for (const auto& c : cases) {
    const std::string why = refusal(c.xml);
    EXPECT_NE(why.find(c.expected), std::string::npos) << "got: " << soda::escape_utf8(why)
                                                       << "\nwanted: " << c.expected;
    EXPECT_TRUE(valid_utf8(why)) << soda::escape_utf8(why);
  }
  // Well-formed names in any script load as they are.
  const auto m = load_model(edit("<string>tiny</string>", "<string>\xe7\x9b\xb8\xe6\x92\xb2 &#x1F600;</string>"));
  ASSERT_TRUE(m) << m.error().to_string();
  EXPECT_EQ(m->name, "\xe7\x9b\xb8\xe6\x92\xb2 \xf0\x9f\x98\x80");
}

// The number in a refusal is quoted cut to 40 bytes, never inside a character.
TEST(ModelXml, QuotesABadNumberCutAtACharacterBoundary) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "\xe2\x82\xac";  // 30 euro signs, 90 bytes
  const std::string why = refusal(edit("<double>60.0</double>", "<double>" + text + "</double>"));
  EXPECT_NE(why.find("x is not a number: '" + text.substr(0, 39) + "'"), std::string::npos)
      << soda::escape_utf8(why);
  EXPECT_TRUE(valid_utf8(why)) << soda::escape_utf8(why);
}

TEST(ModelXml, EnforcesTheLimits) {
  model_limits l;
  l.max_masses = 1;
  EXPECT_NE(refusal(tiny, l).find("more than 1 masses"), std::string::npos) << refusal(tiny, l);
  l = {};
  l.max_links = 1;
  EXPECT_NE(refusal(tiny, l).find("more than 1 springs and muscles"), std::string::npos);
  l = {};
  l.max_file_bytes = 100;
  EXPECT_NE(refusal(tiny, l).find("the limit is 100"), std::string::npos);
}

TEST(ModelXml, KeepsIdOrderWhateverTheFileOrder) {
  // Mass#2 listed before Mass#1: springs still refer to the right masses.
  std::string s(tiny);
  const auto m1 = s.find("<object id=\"Mass#1\"");
  const auto m2 = s.find("<object id=\"Mass#2\"");
  const auto node = s.find("<object id=\"Node#1\"");
  const std::string first = s.substr(m1, m2 - m1), second = s.substr(m2, node - m2);
  s.replace(m1, node - m1, second + first);
  auto swapped = load_model(s);
  auto plain = load_model(tiny);
  ASSERT_TRUE(swapped && plain);
  EXPECT_EQ(*swapped, *plain);
}

}  // namespace
}  // namespace soda
