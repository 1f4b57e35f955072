// Scenario files: parsing to the expected values, each kind of bad input with its clear error
// (naming file, line and key), --set overrides, and the resolved-file round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"
#include "flapsim/scenario/parse.hpp"

using namespace flapsim;
using namespace flapsim::scenario;
using ::testing::HasSubstr;

namespace {

Kind make_kind() {
  Kind k;
  k.name = "schema-test";
  k.summary = "kind used by the scenario tests";
  k.schema.real("flow.speed", 15.0, Schema::positive(), "m/s", "reference speed U0")
      .real("flow.density", 1.225, {0.1, 10.0}, "kg/m^3", "air density")
      .integer("grid.n", 32, {8, 4096}, "nodes per axis")
      .reals("grid.origin", std::vector<double>{-1, -1, -1}, 3, {}, "m", "lower corner")
      .integers("grid.shape", std::vector<std::int64_t>{32, 32, 32}, 3, {1, 1e6}, "nodes")
      .boolean("output.fields", true, "write VTK fields")
      .string("solver.kernel", std::string("hej6"), {"hej2", "hej4", "hej6"}, "Green kernel")
      .real("bird.mass", std::nullopt, Schema::positive(), "kg", "total mass (required)");
  k.run = [](const Params&, RunContext&) {};
  return k;
}

const bool registered = register_kind(make_kind());

// Two keys one edit apart, as the gait's A_sX / A_sY: a typo in letter case must name the
// key it differs from only in case.
const bool registered_case = register_kind([] {
  Kind k;
  k.name = "schema-test-case";
  k.summary = "keys that differ in one letter";
  k.schema.real("gait.A_sX", 0.1, {}, "m", "stroke amplitude along X")
      .real("gait.A_sY", 0.2, {}, "m", "stroke amplitude along Y");
  k.run = [](const Params&, RunContext&) {};
  return k;
}());

std::string msg_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

const char* kValid = R"(kind = "schema-test"
title = "a test"
[flow]
speed = 14.5
[grid]
n = 64
origin = [-2, -1.5, -1.0]
[bird]
mass = 1.2
)";

}  // namespace

TEST(Scenario, ValidFileParsesToExpectedValuesWithDefaults) {
  ASSERT_TRUE(registered);
  Scenario sc = parse_scenario(kValid, "valid.toml");
  ASSERT_NE(sc.kind, nullptr);
  EXPECT_EQ(sc.kind->name, "schema-test");
  EXPECT_EQ(sc.params.string("title"), "a test");
  EXPECT_DOUBLE_EQ(sc.params.real("flow.speed"), 14.5);
  EXPECT_DOUBLE_EQ(sc.params.real("flow.density"), 1.225);  // default
  EXPECT_EQ(sc.params.integer("grid.n"), 64);
  EXPECT_EQ(sc.params.reals("grid.origin"), (std::vector<double>{-2, -1.5, -1.0}));
  EXPECT_TRUE(sc.params.boolean("output.fields"));
  EXPECT_EQ(sc.params.string("solver.kernel"), "hej6");
  EXPECT_DOUBLE_EQ(sc.params.real("bird.mass"), 1.2);
  EXPECT_EQ(sc.params.where("flow.speed"), "valid.toml:4");
  EXPECT_EQ(sc.params.where("flow.density"), "default");
}

TEST(Scenario, UnknownKeyNamesFileLineAndKey) {
  const std::string m = msg_of([] {
    parse_scenario("kind = \"schema-test\"\n[bird]\nmass = 1.2\n[flow]\nsped = 3\n", "f.toml");
  });
  EXPECT_THAT(m, HasSubstr("f.toml:5"));
  EXPECT_THAT(m, HasSubstr("unknown key 'flow.sped'"));
  EXPECT_THAT(m, HasSubstr("did you mean 'flow.speed'"));
}

TEST(Scenario, UnknownKeySuggestsTheKeyThatDiffersOnlyInCase) {
  ASSERT_TRUE(registered_case);
  auto suggestion = [](const std::string& toml_text) {
    return msg_of([&] { parse_scenario("kind = \"schema-test-case\"\n" + toml_text, "c.toml"); });
  };
  EXPECT_THAT(suggestion("[gait]\nA_sx = 1\n"), HasSubstr("did you mean 'gait.A_sX'"));
  EXPECT_THAT(suggestion("[gait]\nA_sy = 1\n"), HasSubstr("did you mean 'gait.A_sY'"));
  // Differing only in case is a match however many letters differ.
  EXPECT_THAT(suggestion("[gait]\na_SX = 1\n"), HasSubstr("did you mean 'gait.A_sX'"));
  // Otherwise the nearest by edit distance, ignoring case.
  EXPECT_THAT(suggestion("[gait]\nA_sYy = 1\n"), HasSubstr("did you mean 'gait.A_sY'"));
  EXPECT_THAT(suggestion("[gait]\nperiod = 1\n"), HasSubstr("flapsim describe KIND"));
}

TEST(Scenario, UnknownTableIsAnError) {
  const std::string m =
      msg_of([] { parse_scenario("kind = \"schema-test\"\n[birb]\nmass = 1.2\n", "f.toml"); });
  EXPECT_THAT(m, HasSubstr("f.toml:2: unknown table [birb]"));
}

TEST(Scenario, WrongTypeNamesKeyAndLine) {
  const std::string m = msg_of([] {
    parse_scenario("kind = \"schema-test\"\n[bird]\nmass = 1.2\n[grid]\nn = 3.5\n", "f.toml");
  });
  EXPECT_THAT(m, HasSubstr("f.toml:5"));
  EXPECT_THAT(m, HasSubstr("'grid.n' must be an integer"));
  const std::string m2 = msg_of(
      [] { parse_scenario("kind = \"schema-test\"\n[bird]\nmass = \"heavy\"\n", "f.toml"); });
  EXPECT_THAT(m2, HasSubstr("f.toml:3"));
  EXPECT_THAT(m2, HasSubstr("'bird.mass' must be a number, got the string \"heavy\""));
  const std::string m3 = msg_of([] {
    parse_scenario("kind = \"schema-test\"\n[bird]\nmass = 1\n[grid]\norigin = [1, 2]\n", "f.toml");
  });
  EXPECT_THAT(m3, HasSubstr("'grid.origin' must be an array of 3 numbers"));
}

TEST(Scenario, OutOfRangeNamesKeyLineAndRange) {
  const std::string m =
      msg_of([] { parse_scenario("kind = \"schema-test\"\n[bird]\nmass = -1.2\n", "f.toml"); });
  EXPECT_THAT(m, HasSubstr("f.toml:3"));
  EXPECT_THAT(m, HasSubstr("'bird.mass' = -1.2 is out of range: must be > 0 kg"));
  const std::string m2 = msg_of([] {
    parse_scenario("kind = \"schema-test\"\n[bird]\nmass = 1\n[solver]\nkernel = \"hej3\"\n",
                   "f.toml");
  });
  EXPECT_THAT(m2, HasSubstr("f.toml:5"));
  EXPECT_THAT(m2, HasSubstr("is not one of \"hej2\", \"hej4\", \"hej6\""));
}

TEST(Scenario, MissingRequiredKeyAndKind) {
  EXPECT_THAT(msg_of([] { parse_scenario("kind = \"schema-test\"\n", "f.toml"); }),
              HasSubstr("missing required key 'bird.mass'"));
  EXPECT_THAT(msg_of([] { parse_scenario("[bird]\nmass = 1\n", "f.toml"); }),
              HasSubstr("missing required key 'kind'"));
  EXPECT_THAT(msg_of([] { parse_scenario("kind = \"nope\"\n", "f.toml"); }),
              HasSubstr("f.toml:1: unknown scenario kind 'nope'"));
}

TEST(Scenario, SyntaxErrorNamesLine) {
  const std::string m = msg_of([] { parse_scenario("kind = \"schema-test\"\n[bird\n", "f.toml"); });
  EXPECT_THAT(m, HasSubstr("f.toml:2"));
  EXPECT_THAT(m, HasSubstr("TOML syntax error"));
}

TEST(Scenario, MissingFile) {
  EXPECT_THAT(msg_of([] { load_scenario("/nonexistent/dir/x.toml"); }),
              HasSubstr("/nonexistent/dir/x.toml: cannot open scenario file"));
}

TEST(Scenario, SetOverridesGoThroughTheSameChecks) {
  Scenario sc = parse_scenario(kValid, "valid.toml",
                               {"flow.speed=16", "solver.kernel=hej2", "grid.shape=[8, 16, 32]"});
  EXPECT_DOUBLE_EQ(sc.params.real("flow.speed"), 16.0);
  EXPECT_EQ(sc.params.string("solver.kernel"), "hej2");
  EXPECT_EQ(sc.params.integers("grid.shape"), (std::vector<std::int64_t>{8, 16, 32}));
  EXPECT_EQ(sc.params.where("flow.speed"), "--set flow.speed=16");

  EXPECT_THAT(msg_of([] { parse_scenario(kValid, "v.toml", {"flow.sped=16"}); }),
              HasSubstr("--set flow.sped=16: unknown key 'flow.sped'"));
  EXPECT_THAT(msg_of([] { parse_scenario(kValid, "v.toml", {"flow.speed=-3"}); }),
              HasSubstr("--set flow.speed=-3: key 'flow.speed' = -3 is out of range"));
  EXPECT_THAT(msg_of([] { parse_scenario(kValid, "v.toml", {"flow.speed=fast"}); }),
              HasSubstr("'flow.speed' must be a number"));
  EXPECT_THAT(msg_of([] { parse_scenario(kValid, "v.toml", {"flow.speed"}); }),
              HasSubstr("expected key.path=value"));
}

TEST(Scenario, ResolvedFileRoundTripsExactly) {
  Scenario sc = parse_scenario(kValid, "valid.toml", {"flow.density=1.1234567890123457"});
  const std::string text = resolved_toml(*sc.kind, sc.params);
  Scenario again = parse_scenario(text, "scenario.resolved.toml");
  EXPECT_EQ(again.params.values(), sc.params.values());
  // Every key is written, defaults included, with its unit as a comment.
  EXPECT_THAT(text, HasSubstr("density = 1.1234567890123457  # [kg/m^3] air density"));
  EXPECT_THAT(text, HasSubstr("[solver]\nkernel = \"hej6\""));
}

TEST(Scenario, DescribeListsEveryKey) {
  const std::string d = describe_kind(*find_kind("schema-test"));
  const Schema schema = full_schema(*find_kind("schema-test"));
  for (const auto& k : schema.keys()) {
    const auto dot = k.path.rfind('.');
    EXPECT_THAT(d, HasSubstr(dot == std::string::npos ? k.path : k.path.substr(dot + 1)));
  }
  EXPECT_THAT(d, HasSubstr("# mass = ...   (required)"));
}

// ---- arrays of tables ([[a.b]]) -------------------------------------------------------------

namespace {

const bool registered_tables = register_kind([] {
  Kind k;
  k.name = "schema-test-tables";
  k.summary = "an array of tables";
  Schema bird;
  bird.string("name", std::string(), {}, "name")
      .real("dx", 0.0, {-10, 10}, "m", "distance behind")
      .real("dy", std::nullopt, {}, "m", "lateral offset (required)")
      .add_key(Key{"phase",
                   Type::Double,
                   0.0,
                   -360,
                   360,
                   false,
                   {"spatial"},
                   -1,
                   "deg",
                   "phase lag, or \"spatial\"",
                   {}});
  k.schema.integer("formation.periods", 2, {1, 10}, "periods")
      .tables("formation.bird", bird, std::vector<Record>{{{"dy", 0.0}}}, "one bird");
  k.run = [](const Params&, RunContext&) {};
  return k;
}());

const char* kTables = R"(kind = "schema-test-tables"
[formation]
periods = 3
[[formation.bird]]
name = "leader"
dy = 0
[[formation.bird]]
name = "follower"
dx = 1.3
dy = 0.5
phase = "spatial"
)";

}  // namespace

TEST(ScenarioTables, ArrayOfTablesParsesWithDefaultsPerTable) {
  ASSERT_TRUE(registered_tables);
  const Scenario sc = parse_scenario(kTables, "t.toml");
  const auto& b = sc.params.tables("formation.bird");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(std::get<std::string>(b[0].at("name")), "leader");
  EXPECT_EQ(std::get<double>(b[0].at("dx")), 0.0);  // default
  EXPECT_EQ(std::get<double>(b[0].at("phase")), 0.0);
  EXPECT_EQ(std::get<double>(b[1].at("dx")), 1.3);
  EXPECT_EQ(std::get<std::string>(b[1].at("phase")), "spatial");
  EXPECT_EQ(sc.params.integer("formation.periods"), 3);
  // The kind's default: one table with its given and default fields.
  const Scenario d = default_scenario(*find_kind("schema-test-tables"));
  ASSERT_EQ(d.params.tables("formation.bird").size(), 1u);
  EXPECT_EQ(std::get<double>(d.params.tables("formation.bird")[0].at("dx")), 0.0);
}

TEST(ScenarioTables, BadFieldsNameTheTableLineAndKey) {
  const std::string base = "kind = \"schema-test-tables\"\n[[formation.bird]]\ndy = 0\n";
  EXPECT_THAT(msg_of([&] { parse_scenario(base + "dz = 1\n", "t.toml"); }),
              AllOf(HasSubstr("t.toml:4"), HasSubstr("unknown key 'dz'"),
                    HasSubstr("table 1 of [[formation.bird]]"), HasSubstr("dx, dy")));
  EXPECT_THAT(
      msg_of([&] { parse_scenario(base + "dx = 11\n", "t.toml"); }),
      AllOf(HasSubstr("t.toml:4"), HasSubstr("formation.bird[1].dx"), HasSubstr("out of range")));
  EXPECT_THAT(msg_of([&] { parse_scenario(base + "phase = \"later\"\n", "t.toml"); }),
              AllOf(HasSubstr("formation.bird[1].phase"), HasSubstr("\"spatial\"")));
  EXPECT_THAT(msg_of([&] { parse_scenario(base + "dx = \"far\"\n", "t.toml"); }),
              AllOf(HasSubstr("formation.bird[1].dx"), HasSubstr("must be a number")));
  EXPECT_THAT(msg_of([&] {
                parse_scenario("kind = \"schema-test-tables\"\n[[formation.bird]]\ndx = 1\n",
                               "t.toml");
              }),
              AllOf(HasSubstr("t.toml:2"), HasSubstr("missing required key 'dy'")));
  EXPECT_THAT(msg_of([&] {
                parse_scenario("kind = \"schema-test-tables\"\n[formation]\nbird = 3\n", "t.toml");
              }),
              AllOf(HasSubstr("t.toml:3"), HasSubstr("array of tables")));
}

TEST(ScenarioTables, SetTakesInlineTablesAndTheResolvedFileRoundTrips) {
  const Scenario sc =
      parse_scenario(kTables, "t.toml", {"formation.bird=[{dy = 1.0}, {dy = -1, dx = 2}]"});
  const auto& b = sc.params.tables("formation.bird");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(std::get<double>(b[1].at("dx")), 2.0);
  EXPECT_EQ(sc.params.where("formation.bird").rfind("--set", 0), 0u);
  for (const Scenario& s : {sc, parse_scenario(kTables, "t.toml")}) {
    const std::string text = resolved_toml(*s.kind, s.params);
    const Scenario back = parse_scenario(text, "resolved.toml");
    EXPECT_EQ(back.params.values(), s.params.values()) << text;
  }
  // The template lists the default tables, and reads back.
  const std::string t = describe_kind(*find_kind("schema-test-tables"));
  EXPECT_THAT(t, HasSubstr("[[formation.bird]]"));
  EXPECT_NO_THROW(parse_scenario(t, "template.toml"));
}
