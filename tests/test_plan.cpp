// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// plan.hpp: the planning stages, each alone: parse_values, read_columns,
// bind_columns (with toy planners), plan_record.
#include "aeroframe/io/plan.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "aeroframe/error.hpp"
#include "temp_file.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::WithinULP;

namespace {

using Names = std::vector<std::string>;

// psi and theta in, chi out: "toy needs --psi --theta (missing ...)" when one lacks.
Planner euler_planner() {
  return [](const Known& known) {
    if (!all_known({"psi", "theta"}, known)) throw_missing("toy", {{"psi", "theta"}}, known);
    Spec s;
    const In psi = s.input(angle("psi")), theta = s.input(angle("theta"));
    const Out chi = s.output(angle("chi", Wrap::pm180));
    s.kernel = [=](RowRef r) { r[chi] = r[psi] - r[theta]; };
    return s;
  };
}

// psi and theta in; theta (a result named as an input), chi and a flag out.
Planner replacing_planner() {
  return [](const Known& known) {
    if (!all_known({"psi", "theta"}, known)) throw_missing("toy", {{"psi", "theta"}}, known);
    Spec s;
    s.input(angle("psi"));
    s.input(angle("theta"));
    s.output(angle("theta"));
    s.output(angle("chi"));
    s.output(flag("ok"));
    s.kernel = [](RowRef) {};
    return s;
  };
}

InputColumns csv_columns(Names names) {
  InputColumns in;
  in.format = InputFormat::csv;
  in.names = std::move(names);
  return in;
}

MapEntry map_entry(std::string name, std::string column, bool from_file = false) {
  MapEntry e;
  e.name = std::move(name);
  e.column = std::move(column);
  e.from_file = from_file;
  return e;
}

Binding bind(const Planner& p, const Names& cols, const std::vector<MapEntry>& map = {}, const Names& keep = {},
             const std::vector<std::pair<std::string, std::string>>& values = {}) {
  const InputColumns in = csv_columns(cols);
  return bind_columns(p, parse_values(values), &in, map, keep);
}

Names names_of(const std::vector<OutColumn>& cols) {
  Names n;
  for (const auto& c : cols) n.push_back(c.name);
  return n;
}

}  // namespace

// ------------------------------------------------------------ parse_values

TEST_CASE("parse_values: constants and sweeps in the order given", "[plan]") {
  const CommandValues cv = parse_values({{"x", "0:20:10"}, {"y", "-2.5"}, {"z", "1:2:0.5"}, {"w", "+3"}});
  CHECK(cv.names == Names{"x", "y", "z", "w"});
  CHECK(cv.sweep == std::vector<int>{0, -1, 1, -1});
  REQUIRE(cv.constants.size() == 4);
  CHECK_THAT(cv.constants[1], WithinULP(-2.5, 0));
  CHECK_THAT(cv.constants[3], WithinULP(3.0, 0));
  REQUIRE(cv.sweeps.size() == 2);
  CHECK(cv.sweeps[0].count == 3);  // 0 10 20
  CHECK_THAT(cv.sweeps[0].at(2), WithinULP(20.0, 0));
  CHECK(cv.sweeps[1].count == 3);  // 1 1.5 2
  CHECK_THAT(cv.sweeps[1].at(1), WithinULP(1.5, 0));
  CHECK(cv.rows == 9);

  const CommandValues none = parse_values({});
  CHECK(none.names.empty());
  CHECK(none.rows == 1);
  CHECK(parse_values({{"a", "5"}}).rows == 1);
  CHECK(parse_values({{"a", "0:99:1"}, {"b", "0:9:1"}}).rows == 1000);
}

TEST_CASE("parse_values: a name twice, a bad number, a bad sweep, too many rows", "[plan]") {
  CHECK_THROWS_AS(parse_values({{"x", "1"}, {"x", "2"}}), UsageError);
  CHECK_THROWS_WITH(parse_values({{"x", "1"}, {"x", "2"}}), Equals("x is given twice"));
  CHECK_THROWS_WITH(parse_values({{"x", "1"}, {"y", "0:1:1"}, {"y", "2"}}), Equals("y is given twice"));
  CHECK_THROWS_AS(parse_values({{"x", "1q"}}), UsageError);
  CHECK_THROWS_WITH(parse_values({{"y", "2"}, {"x", "1q"}}), Equals("x: not a number: \"1q\""));
  CHECK_THROWS_WITH(parse_values({{"x", "nan"}}), Contains("x: "));
  CHECK_THROWS_AS(parse_values({{"x", "0:10:0"}}), UsageError);
  CHECK_THROWS_WITH(parse_values({{"x", "0:10:0"}}), Contains("x: ") && Contains("STEP is 0"));
  CHECK_THROWS_WITH(parse_values({{"a", "0:9999:1"}, {"b", "0:9999:1"}, {"c", "0:9:1"}}),
                    Equals("the sweeps give 1000000000 rows, more than the limit of 100000000"));
  // exactly the limit is fine
  CHECK(parse_values({{"a", "1:10000:1"}, {"b", "1:10000:1"}}).rows == 100'000'000);
}

// ------------------------------------------------------------ read_columns

TEST_CASE("read_columns: CSV, TSV and blanks, the header consumed, the names as written", "[plan]") {
  {
    TempFile f("# a comment\n\nPsi, theta ,\"phi (deg)\"\r\n30,10,20\n");
    InputReader r(f.fd(), 5);  // reads smaller than the header
    const InputColumns c = read_columns(r, InputFormat::automatic, {});
    CHECK(c.format == InputFormat::csv);
    CHECK(c.names == Names{"Psi", "theta", "phi (deg)"});
    CHECK_FALSE(c.empty);
    CHECK(r.line() == 4);  // the first row is line 4
    CHECK(r.peek(9).substr(0, 9) == "30,10,20\n");
  }
  {
    TempFile f("a b\tc\n1\t2\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::automatic, {});
    CHECK(c.format == InputFormat::tsv);
    CHECK(c.names == Names{"a b", "c"});
    CHECK(r.peek(4).substr(0, 4) == "1\t2\n");
  }
  {
    TempFile f("  alpha   beta \n 1  2\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::automatic, {});
    CHECK(c.format == InputFormat::whitespace);
    CHECK(c.names == Names{"alpha", "beta"});
    CHECK(r.line() == 2);
  }
  {  // a format given: its delimiter
    TempFile f("a,b\tc\n1\t2\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::tsv, {});
    CHECK(c.format == InputFormat::tsv);
    CHECK(c.names == Names{"a,b", "c"});
  }
  {  // --columns: the first line is a row, and stays
    TempFile f("1,2\n3,4\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::automatic, {"x", "y"});
    CHECK(c.format == InputFormat::csv);
    CHECK(c.names == Names{"x", "y"});
    CHECK(r.line() == 1);
    CHECK(r.peek(4).substr(0, 4) == "1,2\n");
  }
  {  // a header only
    TempFile f("a,b\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::automatic, {});
    CHECK(c.names == Names{"a", "b"});
    CHECK(r.at_end());
  }
  {  // nothing at all
    TempFile f("# nothing\n\n");
    InputReader r(f.fd());
    const InputColumns c = read_columns(r, InputFormat::automatic, {});
    CHECK(c.empty);
    CHECK(c.names.empty());
    CHECK(c.format == InputFormat::csv);
  }
  {  // a header of numbers is data
    TempFile f("30,10\n1,2\n");
    InputReader r(f.fd());
    CHECK_THROWS_AS(read_columns(r, InputFormat::automatic, {}), UsageError);
  }
}

TEST_CASE("read_columns: NDJSON keys are the union of the first records', nothing consumed", "[plan]") {
  TempFile f("\n{\"psi\":1,\"theta\":2}\n{\"oops\n{\"phi\":3,\"psi\":4}\n{\"Theta\":5,\"matrix\":[[1,0,0],[0,1,0],[0,0,1]]}\n");
  InputReader r(f.fd());
  const InputColumns c = read_columns(r, InputFormat::automatic, {});
  CHECK(c.format == InputFormat::ndjson);
  CHECK(c.names == Names{"psi", "theta", "phi", "Theta", "m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33"});
  CHECK(r.line() == 1);
  CHECK(r.peek(2).substr(0, 2) == "\n{");
  TempFile g("{\"a\":1}\n");
  InputReader rg(g.fd());
  CHECK_THROWS_WITH(read_columns(rg, InputFormat::automatic, {"a"}), Contains("--columns is for delimited input"));
}

// A file is read on to the limits whatever the size of its reads (a pipe
// only to its first good record, which plan.hpp says): once read_columns
// stopped at the first record that parsed, and lost phi with reads of 16 bytes.
TEST_CASE("read_columns: the keys of the first records whatever the read size", "[plan]") {
  TempFile f("{\"psi\":1,\"theta\":2}\n{\"phi\":3,\"psi\":4}\n");
  InputReader r(f.fd(), 16);
  CHECK(read_columns(r, InputFormat::automatic, {}).names == Names{"psi", "theta", "phi"});
}

// Fixed (found by this test): read_columns (plan.cpp) stops at a last NDJSON line without a
// newline ("not all read yet") even at the end of the input, so an NDJSON
// input of records whose last line lacks its newline, e.g. printf
// '{"psi":1,"theta":2}', learns no keys: expected {psi, theta}, got {}.
TEST_CASE("read_columns: an NDJSON record without a final newline", "[plan]") {
  TempFile f("{\"psi\":1,\"theta\":2}");
  InputReader r(f.fd());
  const InputColumns c = read_columns(r, InputFormat::automatic, {});
  CHECK(c.format == InputFormat::ndjson);
  CHECK(c.names == Names{"psi", "theta"});
}

TEST_CASE("read_columns: a JSON array's keys, nothing consumed, an empty array", "[plan]") {
  TempFile f("[\n {\"a\": 1},\n {\"b\": 2, \"a\": 3}\n]\n");
  InputReader r(f.fd());
  const InputColumns c = read_columns(r, InputFormat::automatic, {});
  CHECK(c.format == InputFormat::json);
  CHECK(c.names == Names{"a", "b"});
  CHECK_FALSE(c.empty);
  CHECK(r.peek(1).substr(0, 1) == "[");
  TempFile e(" [ ]\n");
  InputReader re(e.fd());
  const InputColumns ce = read_columns(re, InputFormat::automatic, {});
  CHECK(ce.format == InputFormat::json);
  CHECK(ce.empty);
  CHECK(ce.names.empty());
}

// ------------------------------------------------------------ bind_columns

TEST_CASE("bind_columns: a column by its normalised name", "[plan]") {
  const Binding b = bind(euler_planner(), {"time", "PSI", " Theta"});
  REQUIRE(b.spec.inputs().size() == 2);
  CHECK(b.spec.inputs()[0].name == "psi");
  CHECK(b.column_of == std::vector<int>{1, 2});
  REQUIRE(b.sources.size() == 2);
  CHECK(b.sources[0].kind == SlotSource::Kind::row);
  CHECK(b.sources[1].kind == SlotSource::Kind::row);
  CHECK(b.warnings.empty());
  CHECK(b.kept.empty());
  CHECK_FALSE(b.keep_all);
  // in any order
  CHECK(bind(euler_planner(), {"theta", "x", "psi"}).column_of == std::vector<int>{2, 0});
}

TEST_CASE("bind_columns: --map by exact name and by #N", "[plan]") {
  CHECK(bind(euler_planner(), {"Yaw", "Pitch"}, {map_entry("psi", "Yaw"), map_entry("theta", "Pitch")}).column_of ==
        std::vector<int>{0, 1});
  CHECK(bind(euler_planner(), {"time", "Yaw", "theta"}, {map_entry("psi", "#2")}).column_of == std::vector<int>{1, 2});
  // a map wins over a column of the name
  CHECK(bind(euler_planner(), {"psi", "Yaw", "theta"}, {map_entry("psi", "Yaw")}).column_of == std::vector<int>{1, 2});
  // swapped on purpose
  CHECK(bind(euler_planner(), {"psi", "theta"}, {map_entry("theta", "psi"), map_entry("psi", "theta")}).column_of ==
        std::vector<int>{1, 0});
  // the command line's --map wins over a map file's, in either order
  CHECK(bind(euler_planner(), {"A", "B", "theta"}, {map_entry("psi", "A", true), map_entry("psi", "B")}).column_of ==
        std::vector<int>{1, 2});
  CHECK(bind(euler_planner(), {"A", "B", "theta"}, {map_entry("psi", "B"), map_entry("psi", "A", true)}).column_of ==
        std::vector<int>{1, 2});
  // an entry for a name the command does not use: ignored
  const Binding b = bind(euler_planner(), {"psi", "theta", "Roll"}, {map_entry("phi", "Roll")});
  CHECK(b.column_of == std::vector<int>{0, 1});
  CHECK(b.spec.inputs().size() == 2);
}

TEST_CASE("bind_columns: a --map to a column the input does not have", "[plan]") {
  const Names cols{"Yaw", "theta"};
  CHECK_THROWS_AS(bind(euler_planner(), cols, {map_entry("psi", "Heading")}), UsageError);
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {map_entry("psi", "Heading")}),
                    Equals("--map psi=Heading: the input has no column \"Heading\""));
  // the exact name is needed; a near one is named
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {map_entry("psi", "yaw")}),
                    Equals("--map psi=yaw: the input has no column \"yaw\" (it has \"Yaw\")"));
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {map_entry("psi", "#3")}),
                    Equals("--map psi=#3: the input has 2 columns"));
  // even for a name the command does not use
  CHECK_THROWS_WITH(bind(euler_planner(), {"psi", "theta"}, {map_entry("phi", "Roll")}), Contains("\"Roll\""));
}

TEST_CASE("bind_columns: a map file's entry may name a missing column, unless the input is used", "[plan]") {
  // phi is not used: fine
  const Binding b = bind(euler_planner(), {"psi", "theta"}, {map_entry("phi", "Roll", true)});
  CHECK(b.column_of == std::vector<int>{0, 1});
  // theta from the file, and present
  CHECK(bind(euler_planner(), {"psi", "Pitch"}, {map_entry("theta", "Pitch", true), map_entry("phi", "Roll", true)})
            .column_of == std::vector<int>{0, 1});
  // psi is used and the map's column is missing
  CHECK_THROWS_AS(bind(euler_planner(), {"psi", "theta"}, {map_entry("psi", "Yaw", true)}), UsageError);
  CHECK_THROWS_WITH(bind(euler_planner(), {"psi", "theta"}, {map_entry("psi", "Yaw", true)}),
                    Equals("the map takes psi from \"Yaw\", which the input does not have"));
}

TEST_CASE("bind_columns: command-line values, and a column also given on the command line", "[plan]") {
  const Binding b = bind(euler_planner(), {"psi", "time"}, {}, {}, {{"theta", "5"}});
  CHECK(b.column_of == std::vector<int>{0, -1});
  CHECK(b.sources[0].kind == SlotSource::Kind::row);
  CHECK(b.sources[1].kind == SlotSource::Kind::constant);
  CHECK_THAT(b.sources[1].constant, WithinULP(5.0, 0));
  CHECK_THROWS_AS(bind(euler_planner(), {"psi", "theta"}, {}, {}, {{"theta", "5"}}), UsageError);
  CHECK_THROWS_WITH(bind(euler_planner(), {"psi", "theta"}, {}, {}, {{"theta", "5"}}),
                    Equals("theta is given both as a column and as --theta"));
  CHECK_THROWS_WITH(bind(euler_planner(), {"psi", "Pitch"}, {map_entry("theta", "Pitch")}, {}, {{"theta", "5"}}),
                    Equals("theta is given both as a column and as --theta"));
  // a value the command does not use: said, and left
  const Binding unused = bind(euler_planner(), {"psi", "theta"}, {}, {}, {{"z", "5"}});
  REQUIRE(unused.warnings.size() == 1);
  CHECK(unused.warnings[0] == "warning: z is not used here (this takes psi, theta); it is ignored");
  CHECK(unused.sources.size() == 2);
  // no input: constants and sweeps
  const InputColumns* none = nullptr;
  const CommandValues cv = parse_values({{"theta", "0:10:5"}, {"psi", "30"}});
  const Binding c = bind_columns(euler_planner(), cv, none, {}, {});
  CHECK(c.column_of == std::vector<int>{-1, -1});
  CHECK(c.sources[0].kind == SlotSource::Kind::constant);
  CHECK_THAT(c.sources[0].constant, WithinULP(30.0, 0));
  CHECK(c.sources[1].kind == SlotSource::Kind::row);  // the sweep fills it
  CHECK(c.sweep_slot == std::vector<std::size_t>{1});
  // without an input a map's column is not looked for
  CHECK_NOTHROW(bind_columns(euler_planner(), parse_values({{"psi", "1"}, {"theta", "2"}}), none,
                             {map_entry("phi", "Roll")}, {}));
}

TEST_CASE("bind_columns: a used name repeated in the header gives one warning", "[plan]") {
  const Binding b = bind(euler_planner(), {"psi", "theta", "time", "PSI"});
  CHECK(b.column_of == std::vector<int>{0, 1});  // the first is used
  REQUIRE(b.warnings.size() == 1);
  CHECK(b.warnings[0] ==
        "warning: column \"psi\" appears twice (columns 1 and 4); the first is used (--map psi=#4 takes the other)");
  // a repeated column that is not used: nothing to say
  CHECK(bind(euler_planner(), {"psi", "theta", "x", "x"}).warnings.empty());
  // mapped: the map says which
  const Binding m = bind(euler_planner(), {"psi", "theta", "psi"}, {map_entry("psi", "#3")});
  CHECK(m.column_of == std::vector<int>{2, 1});
  CHECK(m.warnings.empty());
}

TEST_CASE("bind_columns: a missing column gives the hint of names.hpp", "[plan]") {
  CHECK_THROWS_AS(bind(euler_planner(), {"Yaw", "theta"}), MissingInputs);
  CHECK_THROWS_WITH(bind(euler_planner(), {"Yaw", "theta"}), Equals("no column psi; the input has Yaw: --map psi=Yaw"));
  CHECK_THROWS_WITH(bind(euler_planner(), {"time", "Yaw", "Pitch"}),
                    Equals("no column psi, theta; the input has Yaw for psi, Pitch for theta: --map psi=Yaw --map "
                           "theta=Pitch"));
  // nothing likely: the planner's own message
  CHECK_THROWS_WITH(bind(euler_planner(), {"a", "theta"}), Equals("toy needs --psi --theta (missing psi)"));
  // a planner that declares its inputs and leaves the check to the binding
  const Planner lazy = [](const Known&) {
    Spec s;
    s.input(angle("psi"));
    s.input(angle("theta"));
    s.kernel = [](RowRef) {};
    return s;
  };
  CHECK_THROWS_AS(bind(lazy, {"Yaw", "theta"}), MissingInputs);
  CHECK_THROWS_WITH(bind(lazy, {"Yaw", "theta"}), Equals("no column psi; the input has Yaw: --map psi=Yaw"));
  CHECK_THROWS_WITH(bind(lazy, {"a", "theta"}), Equals("missing input psi"));
  // a planner's plain Error is a usage error
  const Planner bad = [](const Known&) -> Spec { throw aeroframe::Error("unknown frame q"); };
  CHECK_THROWS_AS(bind(bad, {"psi"}), UsageError);
  CHECK_THROWS_WITH(bind(bad, {"psi"}), Equals("unknown frame q"));
}

TEST_CASE("bind_columns: --keep by name, #N, any case, all, unknown", "[plan]") {
  const Names cols{"time", "psi", "theta", "Label"};
  CHECK(bind(euler_planner(), cols, {}, {"time"}).kept == std::vector<std::size_t>{0});
  CHECK(bind(euler_planner(), cols, {}, {"#4", "time"}).kept == std::vector<std::size_t>{3, 0});  // in the order asked
  CHECK(bind(euler_planner(), cols, {}, {"TIME", "label"}).kept == std::vector<std::size_t>{0, 3});
  CHECK(bind(euler_planner(), cols, {}, {"psi"}).kept == std::vector<std::size_t>{1});  // an input, kept as text too
  const Binding all = bind(euler_planner(), cols, {}, {"all"});
  CHECK(all.keep_all);
  CHECK(all.kept == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(all.column_of == std::vector<int>{1, 2});
  CHECK_THROWS_AS(bind(euler_planner(), cols, {}, {"nope"}), UsageError);
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {}, {"nope"}),
                    Equals("--keep: the input has no column \"nope\" (it has time,psi,theta,Label)"));
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {}, {"#5"}), Contains("no column \"#5\""));
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {}, {"time", "#1"}), Contains("is named twice"));
  CHECK_THROWS_WITH(bind(euler_planner(), cols, {}, {"all", "time"}), Contains("--keep all keeps every column"));
  // without an input there is nothing to keep
  const InputColumns* none = nullptr;
  CHECK_THROWS_WITH(bind_columns(euler_planner(), parse_values({{"psi", "1"}, {"theta", "2"}}), none, {}, {"time"}),
                    Contains("it is for batch input"));
  CHECK_THROWS_WITH(bind_columns(euler_planner(), parse_values({{"psi", "1"}, {"theta", "2"}}), none, {}, {"all"}),
                    Contains("it is for batch input"));
}

// ------------------------------------------------------------ plan_record

TEST_CASE("plan_record: kept columns, inputs, results", "[plan]") {
  const InputColumns in = csv_columns({"time", "psi", "theta"});
  const Binding b = bind_columns(euler_planner(), parse_values({}), &in, {}, {"time"});
  const auto rec = plan_record(b, &in, {}, false);
  REQUIRE(names_of(rec) == Names{"time", "psi", "theta", "chi"});
  CHECK(rec[0].kind == OutColumn::Kind::text);
  CHECK(rec[0].index == 0);  // the first kept column
  CHECK(rec[1].kind == OutColumn::Kind::value);
  CHECK(rec[1].index == 0);
  CHECK(rec[1].error_index == 0);
  CHECK(rec[2].index == 1);
  CHECK(rec[2].error_index == 1);
  CHECK(rec[3].kind == OutColumn::Kind::value);
  CHECK(rec[3].index == 2);  // after the two inputs
  CHECK(rec[3].error_index == 2);
  for (const auto& c : rec) CHECK_FALSE(c.constant);
}

TEST_CASE("plan_record: a result named as an input replaces it", "[plan]") {
  const InputColumns in = csv_columns({"psi", "theta"});
  const Binding b = bind_columns(replacing_planner(), parse_values({}), &in, {}, {});
  const auto rec = plan_record(b, &in, {}, false);
  REQUIRE(names_of(rec) == Names{"psi", "theta", "chi", "ok"});
  CHECK(rec[0].index == 0);
  CHECK(rec[1].index == 2);        // the result theta (outputs start after the 2 inputs)
  CHECK(rec[1].error_index == 1);  // a failed row shows the input theta
  CHECK(rec[2].index == 3);
  CHECK(rec[2].error_index == 3);
  CHECK(rec[3].kind == OutColumn::Kind::flag);
  CHECK(rec[3].index == 4);
}

TEST_CASE("plan_record: constants of a table", "[plan]") {
  const InputColumns* none = nullptr;
  const Binding b = bind_columns(euler_planner(), parse_values({{"psi", "0:10:5"}, {"theta", "3"}}), none, {}, {});
  const auto table = plan_record(b, none, {}, true);
  REQUIRE(names_of(table) == Names{"psi", "theta", "chi"});
  CHECK_FALSE(table[0].constant);  // a sweep
  CHECK(table[1].constant);
  CHECK_FALSE(table[2].constant);
  for (const auto& c : plan_record(b, none, {}, false)) CHECK_FALSE(c.constant);
  for (const auto& c : plan_record(b, none, {"theta", "chi"}, true)) CHECK_FALSE(c.constant);
}

TEST_CASE("plan_record: --fields chooses and orders", "[plan]") {
  const InputColumns in = csv_columns({"time", "psi", "theta"});
  const Binding b = bind_columns(replacing_planner(), parse_values({}), &in, {}, {"time"});
  auto rec = plan_record(b, &in, {"chi", "psi"}, false);
  REQUIRE(names_of(rec) == Names{"chi", "psi"});
  CHECK(rec[0].index == 3);
  CHECK(rec[1].index == 0);
  rec = plan_record(b, &in, {"theta", "time", "error", "ok"}, false);
  REQUIRE(names_of(rec) == Names{"theta", "time", "error", "ok"});
  CHECK(rec[0].index == 2);
  CHECK(rec[0].error_index == 1);
  CHECK(rec[1].kind == OutColumn::Kind::text);
  CHECK(rec[2].kind == OutColumn::Kind::error);
  CHECK(rec[3].kind == OutColumn::Kind::flag);
  // normalised when no name is exactly so
  rec = plan_record(b, &in, {"CHI", "Time"}, false);
  REQUIRE(names_of(rec) == Names{"chi", "time"});
  CHECK(rec[1].kind == OutColumn::Kind::text);
}

TEST_CASE("plan_record: exact names before normalised ones, inputs and results before kept columns", "[plan]") {
  // v (an input) and V (a result, airspeed)
  const Planner p = [](const Known&) {
    Spec s;
    s.input(plain("v"));
    s.output(plain("V"));
    s.kernel = [](RowRef) {};
    return s;
  };
  const InputColumns in = csv_columns({"v", "psi"});
  const Binding b = bind_columns(p, parse_values({}), &in, {}, {"psi", "v"});
  // all of them: v would be there twice, kept and as the input
  CHECK_THROWS_AS(plan_record(b, &in, {}, false), UsageError);
  auto rec = plan_record(b, &in, {"V"}, false);
  REQUIRE(rec.size() == 1);
  CHECK(rec[0].name == "V");
  CHECK(rec[0].index == 1);  // the result
  rec = plan_record(b, &in, {"v"}, false);
  REQUIRE(rec.size() == 1);
  CHECK(rec[0].kind == OutColumn::Kind::value);  // the input, not the kept column v
  CHECK(rec[0].index == 0);
  rec = plan_record(b, &in, {"PSI"}, false);
  REQUIRE(rec.size() == 1);
  CHECK(rec[0].kind == OutColumn::Kind::text);
  CHECK(rec[0].index == 0);
}

TEST_CASE("plan_record: unknown and repeated fields", "[plan]") {
  const InputColumns in = csv_columns({"time", "psi", "theta"});
  const Binding b = bind_columns(euler_planner(), parse_values({}), &in, {}, {"time"});
  CHECK_THROWS_AS(plan_record(b, &in, {"nope"}, false), UsageError);
  CHECK_THROWS_WITH(plan_record(b, &in, {"nope"}, false),
                    Equals("--fields: unknown field \"nope\" (available: time,psi,theta,chi)"));
  CHECK_THROWS_WITH(plan_record(b, &in, {"chi", "psi", "chi"}, false), Equals("--fields: chi is asked twice"));
  CHECK_THROWS_WITH(plan_record(b, &in, {"chi", "CHI"}, false), Equals("--fields: CHI is asked twice"));
  CHECK_THROWS_WITH(plan_record(b, &in, {"error", "chi", "error"}, false), Equals("--fields: error is asked twice"));
  CHECK_THROWS_AS(plan_record(b, &in, {"error", "error"}, false), UsageError);
}

TEST_CASE("plan_record: --keep all", "[plan]") {
  const InputColumns in = csv_columns({"time", "psi", "theta"});
  const Binding b = bind_columns(euler_planner(), parse_values({}), &in, {}, {"all"});
  const auto rec = plan_record(b, &in, {}, false);
  REQUIRE(names_of(rec) == Names{"time", "psi", "theta", "chi"});  // the row as it was, then the results
  CHECK(rec[0].kind == OutColumn::Kind::text);
  CHECK(rec[1].kind == OutColumn::Kind::text);
  CHECK(rec[1].index == 1);
  CHECK(rec[2].kind == OutColumn::Kind::text);
  CHECK(rec[3].kind == OutColumn::Kind::value);
  CHECK(rec[3].index == 2);
  // a result named like a column: which one would it be?
  const InputColumns in2 = csv_columns({"time", "psi", "Theta"});
  const Binding r = bind_columns(replacing_planner(), parse_values({}), &in2, {}, {"all"});
  CHECK_THROWS_AS(plan_record(r, &in2, {}, false), UsageError);
  CHECK_THROWS_WITH(plan_record(r, &in2, {}, false),
                    Equals("--keep all: the result theta is also an input column (\"Theta\"): choose the fields with "
                           "--fields"));
  // with --fields the choice is made
  CHECK(names_of(plan_record(r, &in2, {"chi", "theta"}, false)) == Names{"chi", "theta"});
}
