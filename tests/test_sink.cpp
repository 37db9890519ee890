// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// sink.hpp: records into bytes, for each output format through make_sink,
// and the cell, number and string writers the sinks share.
#include "aeroframe/io/sink.hpp"

#include <simdjson.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace aeroframe::io;

namespace {

constexpr double absent_nan = std::numeric_limits<double>::quiet_NaN();
using K = OutColumn::Kind;

OutColumn col(std::string name, K kind, std::size_t index, std::size_t error_index, bool constant = false) {
  OutColumn c;
  c.name = std::move(name);
  c.kind = kind;
  c.index = index;
  c.error_index = error_index;
  c.constant = constant;
  return c;
}
OutColumn val(std::string name, std::size_t i) { return col(std::move(name), K::value, i, i); }
OutColumn flg(std::string name, std::size_t i) { return col(std::move(name), K::flag, i, i); }
OutColumn txt(std::string name, std::size_t i) { return col(std::move(name), K::text, i, i); }
OutColumn err_col() { return col("error", K::error, 0, 0); }

Cell text(std::string_view s) { return Cell{s, Cell::Kind::text}; }
Cell quoted(std::string_view s) { return Cell{s, Cell::Kind::csv_quoted}; }
Cell json(std::string_view s) { return Cell{s, Cell::Kind::json}; }
Cell absent() { return Cell{}; }

// One row's data, held for a Record to point into.
struct Row {
  std::vector<double> values;
  std::vector<char> present;
  std::vector<Cell> kept;
  std::uint64_t line = 1;
  std::string error;
  std::string_view unit = "line";
  Record record() const {
    Record r;
    r.values = values.data();
    r.present = present.data();
    r.kept = kept.data();
    r.line = line;
    r.unit = unit;
    r.error = error;
    return r;
  }
};

Row good(std::vector<double> v, std::vector<Cell> kept = {}) {
  Row r;
  r.present.assign(v.size(), 1);
  r.values = std::move(v);
  r.kept = std::move(kept);
  return r;
}

Row bad(std::vector<double> v, std::vector<char> present, std::string error, std::uint64_t line,
        std::vector<Cell> kept = {}) {
  Row r;
  r.values = std::move(v);
  r.present = std::move(present);
  r.kept = std::move(kept);
  r.error = std::move(error);
  r.line = line;
  return r;
}

std::string begin_of(Sink& s) {
  Buffer b;
  s.begin(b);
  return std::string(b.view());
}
std::string record_of(Sink& s, const Row& row) {
  Buffer b;
  s.record(b, row.record());
  return std::string(b.view());
}
std::string finish_of(Sink& s, bool any) {
  Buffer b;
  s.finish(b, any);
  return std::string(b.view());
}
std::string cell(const Cell& c, OutputFormat f) {
  Buffer b;
  write_cell(b, c, f);
  return std::string(b.view());
}

bool valid_json(const std::string& s) {
  simdjson::dom::parser p;
  simdjson::dom::element e;
  return p.parse(s).get(e) == simdjson::SUCCESS;
}

// name (kept), psi, theta (inputs), chi (result), ok (flag), opt (an optional result)
std::vector<OutColumn> layout() {
  return {txt("name", 0), val("psi", 0), val("theta", 1), val("chi", 2), flg("ok", 3), val("opt", 4)};
}
// numbers only: the delimited sink's fast path
std::vector<OutColumn> numbers_layout() {
  return {val("psi", 0), val("theta", 1), val("chi", 2), flg("ok", 3), val("opt", 4)};
}

}  // namespace

TEST_CASE("Buffer: the bytes written survive every growth, truncate and clear") {
  Buffer b(4);  // grows many times below
  std::string expected;
  for (int k = 0; k < 2000; ++k) {
    const std::string piece = std::to_string(k * 7919) + (k % 3 ? "," : "\n");
    b.put(piece);
    expected += piece;
    if (k % 10 == 0) {
      char* p = b.reserve(40);  // room reserved ahead, only 2 bytes committed
      p[0] = 'r';
      p[1] = ';';
      b.commit(p + 2);
      expected += "r;";
    }
  }
  CHECK(b.view() == expected);
  CHECK(b.size() == expected.size());
  b.truncate(10);
  b.put(std::string(5000, 'z'));  // a growth after a truncation keeps the 10 bytes, not the old ones past them
  CHECK(b.view() == expected.substr(0, 10) + std::string(5000, 'z'));
  b.clear();
  CHECK(b.empty());
  b.put('q');
  CHECK(b.view() == "q");
}

TEST_CASE("CSV and TSV: the header row", "[sink]") {
  auto csv = make_sink(OutputFormat::csv, layout(), {});
  CHECK(begin_of(*csv) == "name,psi,theta,chi,ok,opt\n");
  auto tsv = make_sink(OutputFormat::tsv, layout(), {});
  CHECK(begin_of(*tsv) == "name\tpsi\ttheta\tchi\tok\topt\n");
  // a name that needs quotes in CSV has them; TSV has no quoting
  auto q = make_sink(OutputFormat::csv, {txt("a,b", 0), txt("say \"x\"", 1)}, {});
  CHECK(begin_of(*q) == "\"a,b\",\"say \"\"x\"\"\"\n");
  auto qt = make_sink(OutputFormat::tsv, {txt("a,b", 0)}, {});
  CHECK(begin_of(*qt) == "a,b\n");
  SinkOptions no_header;
  no_header.header = false;
  CHECK(begin_of(*make_sink(OutputFormat::csv, layout(), no_header)).empty());
  CHECK(begin_of(*make_sink(OutputFormat::tsv, layout(), no_header)).empty());
  // NDJSON and the table have nothing before the first record
  CHECK(begin_of(*make_sink(OutputFormat::ndjson, layout(), {})).empty());
  CHECK(begin_of(*make_sink(OutputFormat::table, layout(), {})).empty());
}

TEST_CASE("CSV and TSV: numbers shortest round-trip, flags, -0, absent optional", "[sink]") {
  const Row r = good({30.5, -0.0, 0.1 + 0.2, 1, absent_nan}, {text("Alice")});
  const Row r2 = good({-179.99999999999997, 1e-5, 1e16, 0, 2.5}, {text("Bob")});
  auto csv = make_sink(OutputFormat::csv, layout(), {});
  CHECK(record_of(*csv, r) == "Alice,30.5,0,0.30000000000000004,1,\n");
  CHECK(record_of(*csv, r2) == "Bob,-179.99999999999997,1e-05,1e+16,0,2.5\n");
  auto tsv = make_sink(OutputFormat::tsv, layout(), {});
  CHECK(record_of(*tsv, r) == "Alice\t30.5\t0\t0.30000000000000004\t1\t\n");
  // the same values without the kept column (numbers only)
  auto fast = make_sink(OutputFormat::csv, numbers_layout(), {});
  CHECK(record_of(*fast, r) == "30.5,0,0.30000000000000004,1,\n");
  CHECK(record_of(*fast, r2) == "-179.99999999999997,1e-05,1e+16,0,2.5\n");
  auto fast_tsv = make_sink(OutputFormat::tsv, numbers_layout(), {});
  CHECK(record_of(*fast_tsv, r2) == "-179.99999999999997\t1e-05\t1e+16\t0\t2.5\n");
  // a flag is 1 for any non-zero value
  CHECK(record_of(*fast, good({0, 0, 0, 0.5, 0})) == "0,0,0,1,0\n");
}

TEST_CASE("numbers with a precision", "[sink]") {
  SinkOptions o;
  o.precision = 4;
  const Row r = good({30.5, 1.0 / 3, 12345.678, 1, -0.0}, {text("x")});
  CHECK(record_of(*make_sink(OutputFormat::csv, numbers_layout(), o), r) == "30.5,0.3333,1.235e+04,1,0\n");
  CHECK(record_of(*make_sink(OutputFormat::csv, layout(), o), r) == "x,30.5,0.3333,1.235e+04,1,0\n");
  CHECK(record_of(*make_sink(OutputFormat::ndjson, numbers_layout(), o), r) ==
        "{\"psi\":30.5,\"theta\":0.3333,\"chi\":1.235e+04,\"ok\":true,\"opt\":0}\n");
  auto t = make_sink(OutputFormat::table, numbers_layout(), o);
  Buffer b;
  t->record(b, r.record());
  t->finish(b, true);
  CHECK(b.view() == "psi    30.5\ntheta  0.3333\nchi    1.235e+04\nok     true\nopt    0\n");
}

TEST_CASE("CSV and TSV: an error record keeps the present inputs and the kept text", "[sink]") {
  // theta did not parse; the results are not known (the values there are junk)
  const Row e = bad({30.5, 999, 777, 1, 5}, {1, 0, 0, 0, 0}, "theta: not a number: \"x\"", 7, {text("Alice")});
  CHECK(record_of(*make_sink(OutputFormat::csv, layout(), {}), e) == "Alice,30.5,,,,\n");
  CHECK(record_of(*make_sink(OutputFormat::tsv, layout(), {}), e) == "Alice\t30.5\t\t\t\t\n");
  CHECK(record_of(*make_sink(OutputFormat::csv, numbers_layout(), {}), e) == "30.5,,,,\n");
  // with an error column: the message, quoted for CSV; empty on a good row
  auto with_error = layout();
  with_error.push_back(err_col());
  CHECK(record_of(*make_sink(OutputFormat::csv, with_error, {}), e) ==
        "Alice,30.5,,,,,\"theta: not a number: \"\"x\"\"\"\n");
  CHECK(record_of(*make_sink(OutputFormat::tsv, with_error, {}), e) == "Alice\t30.5\t\t\t\t\ttheta: not a number: \"x\"\n");
  CHECK(record_of(*make_sink(OutputFormat::csv, with_error, {}), good({1, 2, 3, 0, 4}, {text("A")})) == "A,1,2,3,0,4,\n");
  CHECK(record_of(*make_sink(OutputFormat::csv, {err_col()}, {}), bad({}, {}, "a, b", 3)) == "\"a, b\"\n");
}

TEST_CASE("an error record shows the input where a result replaces it (error_index)", "[sink]") {
  // psi is a result named as an input: value 2 on a good row, the input 0 on a bad one
  const std::vector<OutColumn> cols = {col("psi", K::value, 2, 0), val("theta", 1)};
  const Row g = good({400, 10, 40});
  const Row e = bad({400, 10, 40}, {1, 1, 0}, "no result", 3);
  for (const auto f : {OutputFormat::csv, OutputFormat::tsv}) {
    auto s = make_sink(f, cols, {});
    const char d = f == OutputFormat::csv ? ',' : '\t';
    CHECK(record_of(*s, g) == std::string("40") + d + "10\n");
    CHECK(record_of(*s, e) == std::string("400") + d + "10\n");
  }
  auto t = make_sink(OutputFormat::table, cols, {});
  Buffer b;
  t->record(b, g.record());
  t->record(b, e.record());
  t->finish(b, true);
  CHECK(b.view() == "psi  theta\n 40     10\n400     10\n");
}

TEST_CASE("CSV and TSV: a record with nothing in it is \"\", never an empty line", "[sink]") {
  for (const auto f : {OutputFormat::csv, OutputFormat::tsv}) {
    INFO((f == OutputFormat::csv ? "csv" : "tsv"));
    auto none = make_sink(f, {}, {});
    CHECK(begin_of(*none) == "\"\"\n");
    CHECK(record_of(*none, good({})) == "\"\"\n");
    // an empty kept cell, an absent one, the error column of a good row
    CHECK(record_of(*make_sink(f, {txt("name", 0)}, {}), good({}, {text("")})) == "\"\"\n");
    CHECK(record_of(*make_sink(f, {txt("name", 0)}, {}), good({}, {absent()})) == "\"\"\n");
    CHECK(record_of(*make_sink(f, {err_col()}, {}), good({})) == "\"\"\n");
    // an input that did not parse, in a failed row
    CHECK(record_of(*make_sink(f, {val("psi", 0)}, {}), bad({0}, {0}, "psi: empty value", 2)) == "\"\"\n");
  }
}

// Fixed (found by this test): DelimitedSink::record's numbers-only path (sink.cpp) writes nothing
// for an absent optional (NaN) and then '\n', without the "" check of the
// general path: a record whose only field is an absent optional result is
// an empty line, which CSV readers skip.
TEST_CASE("CSV and TSV: a record of one absent optional result is \"\"", "[sink]") {
  CHECK(record_of(*make_sink(OutputFormat::csv, {val("opt", 0)}, {}), good({absent_nan})) == "\"\"\n");
  CHECK(record_of(*make_sink(OutputFormat::tsv, {val("opt", 0)}, {}), good({absent_nan})) == "\"\"\n");
}

TEST_CASE("JSON: records, flags, null for an absent optional, error records", "[sink]") {
  const Row r = good({30.5, -0.0, 0.1 + 0.2, 1, absent_nan}, {text("Alice")});
  const std::string obj = "{\"name\":\"Alice\",\"psi\":30.5,\"theta\":0,\"chi\":0.30000000000000004,\"ok\":true,\"opt\":null}";
  auto nd = make_sink(OutputFormat::ndjson, layout(), {});
  CHECK(record_of(*nd, r) == obj + "\n");
  CHECK(valid_json(obj));
  CHECK(record_of(*nd, good({1, 2, 3, 0, 4}, {json("{\"id\":[1,2]}")})) ==
        "{\"name\":{\"id\":[1,2]},\"psi\":1,\"theta\":2,\"chi\":3,\"ok\":false,\"opt\":4}\n");
  auto arr = make_sink(OutputFormat::json, layout(), {});
  CHECK(record_of(*arr, r) == ",\n" + obj);

  // a failed row: its kept columns first, then the line and the message; no values
  const Row e = bad({30.5, 999, 777, 1, 5}, {1, 0, 0, 0, 0}, "theta: not a number: \"x\"", 7, {text("Alice")});
  CHECK(record_of(*nd, e) == "{\"name\":\"Alice\",\"line\":7,\"error\":\"theta: not a number: \\\"x\\\"\"}\n");
  CHECK(record_of(*arr, e) == ",\n{\"name\":\"Alice\",\"line\":7,\"error\":\"theta: not a number: \\\"x\\\"\"}");
  // a kept column after the values still comes before line and error
  auto late = make_sink(OutputFormat::ndjson, {val("psi", 0), txt("id", 0)}, {});
  CHECK(record_of(*late, bad({1}, {1}, "bad", 12, {json("42")})) == "{\"id\":42,\"line\":12,\"error\":\"bad\"}\n");
  // a key the row does not have is left out
  CHECK(record_of(*nd, bad({0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, "missing key psi", 2, {absent()})) ==
        "{\"line\":2,\"error\":\"missing key psi\"}\n");
  CHECK(record_of(*nd, good({1, 2, 3, 1, 4}, {absent()})) == "{\"psi\":1,\"theta\":2,\"chi\":3,\"ok\":true,\"opt\":4}\n");
  // a sweep's row
  Row s = bad({1, 2, 3, 0, 0}, {1, 1, 0, 0, 0}, "no", 5, {text("z")});
  s.unit = "row";
  CHECK(record_of(*nd, s) == "{\"name\":\"z\",\"row\":5,\"error\":\"no\"}\n");
  // the error field of a good row is null
  auto with_error = make_sink(OutputFormat::ndjson, {val("psi", 0), err_col()}, {});
  CHECK(record_of(*with_error, good({1})) == "{\"psi\":1,\"error\":null}\n");
  CHECK(record_of(*with_error, bad({1}, {1}, "x", 3)) == "{\"line\":3,\"error\":\"x\"}\n");
}

TEST_CASE("JSON array: the separator of the first record, and finish", "[sink]") {
  auto arr = make_sink(OutputFormat::json, {val("a", 0)}, {});
  REQUIRE(arr->separator() == 1);
  CHECK(begin_of(*arr) == "[");
  const std::string r1 = record_of(*arr, good({1})), r2 = record_of(*arr, good({2}));
  CHECK(r1 == ",\n{\"a\":1}");
  // the writer drops separator() bytes from the first record of the output
  const std::string whole = begin_of(*arr) + r1.substr(arr->separator()) + r2 + finish_of(*arr, true);
  CHECK(whole == "[\n{\"a\":1},\n{\"a\":2}\n]\n");
  CHECK(valid_json(whole));
  CHECK(finish_of(*arr, false) == "]\n");
  CHECK(begin_of(*arr) + finish_of(*arr, false) == "[]\n");
  CHECK(valid_json(begin_of(*arr) + finish_of(*arr, false)));
  // NDJSON and CSV: nothing to drop, nothing to finish
  auto nd = make_sink(OutputFormat::ndjson, {val("a", 0)}, {});
  CHECK(nd->separator() == 0);
  CHECK(finish_of(*nd, true).empty());
  CHECK(make_sink(OutputFormat::csv, {val("a", 0)}, {})->separator() == 0);
  CHECK(finish_of(*make_sink(OutputFormat::csv, {val("a", 0)}, {}), true).empty());
}

TEST_CASE("JSON: m11 ... m33 together are one matrix key", "[sink]") {
  std::vector<OutColumn> cols = {val("psi", 0)};
  for (std::size_t k = 0; k < 9; ++k) cols.push_back(val(std::string(matrix_names[k]), k + 1));
  cols.push_back(flg("ok", 10));
  const Row r = good({10, 1, 2, 3, 4, 5, 6, 7, 8, 0.5, 0});
  const std::string m = "{\"psi\":10,\"matrix\":[[1,2,3],[4,5,6],[7,8,0.5]],\"ok\":false}";
  CHECK(record_of(*make_sink(OutputFormat::ndjson, cols, {}), r) == m + "\n");
  CHECK(record_of(*make_sink(OutputFormat::json, cols, {}), r) == ",\n" + m);
  CHECK(valid_json(m));
  // CSV keeps the nine columns
  CHECK(begin_of(*make_sink(OutputFormat::csv, cols, {})) == "psi,m11,m12,m13,m21,m22,m23,m31,m32,m33,ok\n");
  CHECK(record_of(*make_sink(OutputFormat::csv, cols, {}), r) == "10,1,2,3,4,5,6,7,8,0.5,0\n");
  // the matrix of a failed row is not shown
  CHECK(record_of(*make_sink(OutputFormat::ndjson, cols, {}), bad(r.values, std::vector<char>(11, 0), "e", 4)) ==
        "{\"line\":4,\"error\":\"e\"}\n");
  // not all nine, or not in order: separate keys
  std::vector<OutColumn> eight(cols.begin(), cols.begin() + 9);
  CHECK(record_of(*make_sink(OutputFormat::ndjson, eight, {}), r) ==
        "{\"psi\":10,\"m11\":1,\"m12\":2,\"m13\":3,\"m21\":4,\"m22\":5,\"m23\":6,\"m31\":7,\"m32\":8}\n");
  std::vector<OutColumn> swapped = cols;
  std::swap(swapped[1], swapped[2]);  // m12 before m11
  CHECK(record_of(*make_sink(OutputFormat::ndjson, swapped, {}), r) ==
        "{\"psi\":10,\"m12\":2,\"m11\":1,\"m13\":3,\"m21\":4,\"m22\":5,\"m23\":6,\"m31\":7,\"m32\":8,\"m33\":0.5,"
        "\"ok\":false}\n");
}

TEST_CASE("table: one record is a name/value list", "[sink]") {
  auto t = make_sink(OutputFormat::table, {val("psi", 0), val("theta", 1), flg("big", 2), val("opt", 3), txt("label", 0)}, {});
  CHECK(t->clone() == nullptr);  // it keeps state: one and only
  Buffer b;
  t->record(b, good({30, -5.5, 1, absent_nan}, {quoted("\"a,b\"")}).record());
  CHECK(b.empty());  // held until finish
  t->finish(b, true);
  CHECK(b.view() == "psi    30\ntheta  -5.5\nbig    true\nopt    -\nlabel  a,b\n");
}

TEST_CASE("table: rows aligned right, constants once above them", "[sink]") {
  auto t = make_sink(OutputFormat::table,
                     {col("x", K::value, 0, 0, true), val("y", 1), col("z", K::value, 2, 2, true), val("s", 3)}, {});
  Buffer b;
  t->record(b, good({5, 1, 7, -1}).record());
  t->record(b, good({5, 10, 7, 2.5}).record());
  t->record(b, good({5, 100, 7, 30}).record());
  CHECK(b.empty());
  t->finish(b, true);
  CHECK(b.view() == "# x = 5, z = 7\n  y    s\n  1   -1\n 10  2.5\n100   30\n");
}

TEST_CASE("table: flags, absent values, kept text and errors in rows", "[sink]") {
  auto t = make_sink(OutputFormat::table, {val("x", 0), val("s", 1), flg("f", 2), txt("k", 0), err_col()}, {});
  Buffer b;
  t->record(b, good({1, 2, 0}, {json("\"a b\"")}).record());
  t->record(b, bad({3, 9, 9}, {1, 0, 0}, "bad row", 2, {absent()}).record());
  t->finish(b, true);
  CHECK(b.view() ==
        "x  s      f    k    error\n"
        "1  2  false  a b        -\n"
        "3  -      -    -  bad row\n");
}

TEST_CASE("table: widths come from the first 256 rows, then rows stream", "[sink]") {
  auto t = make_sink(OutputFormat::table, {val("v", 0)}, {});
  Buffer b;
  for (int k = 0; k < 255; ++k) t->record(b, good({1}).record());
  CHECK(b.empty());
  t->record(b, good({2}).record());  // the 256th: the header and the rows so far
  std::string expect = "v\n";
  for (int k = 0; k < 255; ++k) expect += "1\n";
  expect += "2\n";
  CHECK(b.view() == expect);
  t->record(b, good({1000}).record());  // wider than the widths: its line is wider
  t->record(b, good({3}).record());
  t->finish(b, true);
  CHECK(b.view() == expect + "1000\n3\n");
}

TEST_CASE("write_cell: every kind of cell into every format", "[sink]") {
  using F = OutputFormat;
  // absent
  CHECK(cell(absent(), F::csv) == "");
  CHECK(cell(absent(), F::tsv) == "");
  CHECK(cell(absent(), F::json) == "null");
  CHECK(cell(absent(), F::ndjson) == "null");
  CHECK(cell(absent(), F::table) == "");

  // delimited text, unquoted
  CHECK(cell(text("abc"), F::csv) == "abc");
  CHECK(cell(text("abc"), F::tsv) == "abc");
  CHECK(cell(text("abc"), F::json) == "\"abc\"");
  CHECK(cell(text("abc"), F::ndjson) == "\"abc\"");
  CHECK(cell(text("abc"), F::table) == "abc");
  CHECK(cell(text("a,b"), F::csv) == "\"a,b\"");  // from TSV: quoted for CSV
  CHECK(cell(text("a,b"), F::tsv) == "a,b");
  CHECK(cell(text("say \"hi\""), F::csv) == "\"say \"\"hi\"\"\"");
  CHECK(cell(text("say \"hi\""), F::json) == "\"say \\\"hi\\\"\"");
  // a number keeps its own digits in JSON
  CHECK(cell(text("7.155591674745665E-9"), F::json) == "7.155591674745665E-9");
  CHECK(cell(text("239.89999389648438"), F::json) == "239.89999389648438");
  CHECK(cell(text("239.89999389648438"), F::ndjson) == "239.89999389648438");
  CHECK(cell(text("-0"), F::json) == "-0");
  CHECK(cell(text("1e5"), F::json) == "1e5");
  CHECK(cell(text("7.155591674745665E-9"), F::csv) == "7.155591674745665E-9");
  // ... and what JSON cannot hold as a number is a string; empty is null
  CHECK(cell(text("+5"), F::json) == "\"+5\"");
  CHECK(cell(text("5."), F::json) == "\"5.\"");
  CHECK(cell(text(".5"), F::json) == "\".5\"");
  CHECK(cell(text("01"), F::json) == "\"01\"");
  CHECK(cell(text("NaN"), F::json) == "\"NaN\"");
  CHECK(cell(text("abc"), F::ndjson) == "\"abc\"");
  CHECK(cell(text(""), F::json) == "null");
  CHECK(cell(text(""), F::ndjson) == "null");
  CHECK(cell(text(""), F::csv) == "");
  CHECK(cell(text("+5"), F::csv) == "+5");  // CSV: as it was
  CHECK(cell(text("01"), F::tsv) == "01");

  // a CSV field with its quotes
  CHECK(cell(quoted("\"a,b\""), F::csv) == "\"a,b\"");  // verbatim
  CHECK(cell(quoted("\"a,b\""), F::tsv) == "a,b");
  CHECK(cell(quoted("\"a,b\""), F::json) == "\"a,b\"");
  CHECK(cell(quoted("\"a,b\""), F::table) == "a,b");
  CHECK(cell(quoted("\"say \"\"hi\"\"\""), F::csv) == "\"say \"\"hi\"\"\"");
  CHECK(cell(quoted("\"say \"\"hi\"\"\""), F::tsv) == "say \"hi\"");
  CHECK(cell(quoted("\"say \"\"hi\"\"\""), F::json) == "\"say \\\"hi\\\"\"");
  CHECK(cell(quoted("\"12.5\""), F::json) == "12.5");
  CHECK(cell(quoted("\"12.5\""), F::csv) == "\"12.5\"");
  CHECK(cell(quoted("\"+5\""), F::json) == "\"+5\"");
  CHECK(cell(quoted("\"\""), F::json) == "null");
  CHECK(cell(quoted("\"\""), F::csv) == "\"\"");

  // a JSON value as written
  CHECK(cell(json("\"a,b\""), F::csv) == "\"a,b\"");  // decoded, and quoted for its comma
  CHECK(cell(json("\"plain\""), F::csv) == "plain");
  CHECK(cell(json("\"a\\\"b\""), F::csv) == "\"a\"\"b\"");
  CHECK(cell(json("\"a\\\"b\""), F::tsv) == "a\"b");
  CHECK(cell(json("\"a\\\\b\""), F::csv) == "a\\b");
  CHECK(cell(json("\"\\u00e9t\\u00e9\""), F::csv) == "\xC3\xA9t\xC3\xA9");
  CHECK(cell(json("\"\\ud83d\\ude00\""), F::csv) == "\xF0\x9F\x98\x80");  // a surrogate pair
  CHECK(cell(json("\"line\\nbreak\""), F::csv) == "\"line\nbreak\"");
  CHECK(cell(json("1.5e3"), F::csv) == "1.5e3");
  CHECK(cell(json("{\"x\":1}"), F::csv) == "\"{\"\"x\"\":1}\"");
  CHECK(cell(json("[1,2]"), F::csv) == "\"[1,2]\"");
  CHECK(cell(json("[1,2]"), F::tsv) == "[1,2]");
  CHECK(cell(json("\"a,b\""), F::table) == "a,b");
  // JSON into JSON: verbatim, escapes and all
  for (const char* v : {"\"a,b\"", "\"\\u00e9\"", "1.5e3", "-0", "{\"x\":[1,{\"y\":null}]}", "[1,2]", "true", "null"}) {
    INFO(v);
    CHECK(cell(json(v), F::json) == v);
    CHECK(cell(json(v), F::ndjson) == v);
  }
}

// Fixed (found by this test): a JSON string holding a tab or a newline is written into TSV
// decoded (write_cell's plain_text), with nothing done about the tab or the
// newline: the record gets an extra field, or is cut into two lines.
TEST_CASE("write_cell: a TSV record stays one line of its fields", "[sink]") {
  auto tsv = make_sink(OutputFormat::tsv, {txt("k", 0), val("x", 0)}, {});
  const std::string a = record_of(*tsv, good({1}, {json("\"a\\tb\"")}));
  CHECK(std::count(a.begin(), a.end(), '\t') == 1);
  const std::string b = record_of(*tsv, good({1}, {json("\"a\\nb\"")}));
  CHECK(std::count(b.begin(), b.end(), '\n') == 1);
}

TEST_CASE("is_json_number", "[sink]") {
  for (const char* yes : {"0", "-0", "12", "1.5", "-1.5", "1e5", "1E+5", "1e-05", "-1.5e-3", "0.0",
                          "7.155591674745665E-9", "239.89999389648438", "123456789012345678901234567890"}) {
    INFO(yes);
    CHECK(is_json_number(yes));
  }
  for (const char* no : {"", "-", "+5", "5.", ".5", "01", "-01", "00", "1e", "1e+", "1.e5", "abc", "0x10", "1.5.2",
                         " 1", "1 ", "NaN", "Infinity", "-Infinity", "1,5", "--1", "1e5.5"}) {
    INFO(no);
    CHECK_FALSE(is_json_number(no));
  }
}

TEST_CASE("json_string: quotes, escapes, UTF-8 kept and invalid UTF-8 replaced", "[sink]") {
  const std::string fffd = "\xEF\xBF\xBD";
  CHECK(json_string("") == "\"\"");
  CHECK(json_string("abc") == "\"abc\"");
  CHECK(json_string("a\"b\\c/") == "\"a\\\"b\\\\c/\"");
  CHECK(json_string("tab\there\nnl\rcr\x01") == "\"tab\\there\\nnl\\rcr\\u0001\"");
  CHECK(json_string(std::string("\x01\x1f\x7f", 3)) == "\"\\u0001\\u001f\x7f\"");
  CHECK(json_string(std::string("a\0b", 3)) == "\"a\\u0000b\"");
  // valid UTF-8 as it is: 2, 3 and 4 bytes
  CHECK(json_string("\xC3\xA9t\xC3\xA9") == "\"\xC3\xA9t\xC3\xA9\"");
  CHECK(json_string("\xE2\x82\xAC") == "\"\xE2\x82\xAC\"");
  CHECK(json_string("\xF0\x9F\x98\x80") == "\"\xF0\x9F\x98\x80\"");
  CHECK(json_string("\xF4\x8F\xBF\xBF") == "\"\xF4\x8F\xBF\xBF\"");  // U+10FFFF, the last
  // invalid: a byte each
  CHECK(json_string("\xFF") == "\"" + fffd + "\"");
  CHECK(json_string("a\xC3") == "\"a" + fffd + "\"");                       // cut short
  CHECK(json_string("\xC3(") == "\"" + fffd + "(\"");                       // not a continuation
  CHECK(json_string("\x80") == "\"" + fffd + "\"");                         // a lone continuation
  CHECK(json_string("\xC0\x80") == "\"" + fffd + fffd + "\"");              // overlong
  CHECK(json_string("\xE0\x80\x80") == "\"" + fffd + fffd + fffd + "\"");   // overlong
  CHECK(json_string("\xED\xA0\x80") == "\"" + fffd + fffd + fffd + "\"");   // a surrogate
  CHECK(json_string("\xF4\x90\x80\x80") == "\"" + fffd + fffd + fffd + fffd + "\"");  // past U+10FFFF
  CHECK(valid_json(json_string("\xC0\x80\xED\xA0\x80 ok \xC3\xA9")));
}

// Fixed (found by this test): json_string (sink.cpp) takes any lead byte from 0xE0 up, 0xF5-0xFF
// too, as the start of a 3-byte sequence: "\xF5\x80\x80" and
// "\xFF\xBF\xBF" are copied to the output as they are, which is not UTF-8
// and so not valid JSON.  Expected: each byte replaced by U+FFFD.
TEST_CASE("json_string: lead bytes 0xF5-0xFF are never valid", "[sink]") {
  const std::string fffd = "\xEF\xBF\xBD";
  CHECK(json_string("\xF5\x80\x80") == "\"" + fffd + fffd + fffd + "\"");
  CHECK(json_string("\xFF\xBF\xBF") == "\"" + fffd + fffd + fffd + "\"");
  CHECK(valid_json(json_string("\xF8\x88\x80\x80")));
}

TEST_CASE("write_cell: a kept quoted CSV field that is not well formed is quoted again, not copied", "[sink]") {
  using F = OutputFormat;
  auto q = [](std::string_view raw) { return Cell{raw, Cell::Kind::csv_quoted}; };
  CHECK(cell(q("\"a,b\""), F::csv) == "\"a,b\"");              // well formed: as it was
  CHECK(cell(q("  \"x \"\"y\"\"\""), F::csv) == "  \"x \"\"y\"\"\"");
  CHECK(cell(q("\"a\n1,2,3"), F::csv) == "\"\"\"a\n1,2,3\"");  // never closed: its bytes, quoted
  CHECK(cell(q("\"a\"b"), F::csv) == "\"\"\"a\"\"b\"");         // junk after the closing quote
  CHECK(cell(q("\"a\"\""), F::csv) == "\"\"\"a\"\"\"\"\"");     // the last quote is an escaped one
}
