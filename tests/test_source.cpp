// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/source.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "aeroframe/error.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

// A file holding `text`, read from its start.
struct TempInput {
  std::FILE* f;
  explicit TempInput(const std::string& text) : f(std::tmpfile()) {
    std::fwrite(text.data(), 1, text.size(), f);
    std::fflush(f);
    std::rewind(f);
  }
  ~TempInput() { std::fclose(f); }
  int fd() const { return fileno(f); }
};

struct Row {
  std::uint64_t line;
  std::vector<double> values;
  std::vector<bool> present;
  std::string error;
};

std::vector<Row> read_all(RowSource& src) {
  std::vector<Row> rows;
  const std::size_t n = src.columns().size();
  std::vector<double> v(n + 1);
  std::unique_ptr<bool[]> p(new bool[n + 1]);
  RowStatus st;
  while (src.next(v.data(), p.get(), st)) {
    Row r{st.line, {}, {}, st.error};
    for (std::size_t c = 0; c < n; ++c) {
      r.values.push_back(p[c] ? v[c] : -999);
      r.present.push_back(p[c]);
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<Row> parse(const std::string& text, InputFormat f = InputFormat::automatic,
                       std::vector<std::string> cols = {}, std::vector<std::string>* names = nullptr) {
  TempInput in(text);
  auto src = open_batch(in.fd(), f, cols);
  if (names) *names = src->columns();
  return read_all(*src);
}

}  // namespace

TEST_CASE("LineReader: lines across chunk boundaries, CRLF, no final newline, long lines") {
  TempInput in("abc\r\ndefghijklmnopqrstuvwxyz0123456789\n\nlast");
  LineReader r(in.fd(), 8);  // smaller than a line: the buffer must grow
  std::string_view l;
  REQUIRE(r.next(l));
  CHECK(l == "abc");
  REQUIRE(r.next(l));
  CHECK(l == "defghijklmnopqrstuvwxyz0123456789");
  REQUIRE(r.next(l));
  CHECK(l.empty());
  REQUIRE(r.next(l));
  CHECK(l == "last");
  CHECK(r.line_number() == 4);
  CHECK_FALSE(r.next(l));
}

TEST_CASE("CSV with comments, blank lines, BOM, CRLF, quotes and blanks") {
  std::vector<std::string> names;
  const auto rows = parse("\xEF\xBB\xBF# a comment\n\nPsi, theta ,\"phi\"\r\n30,10,20\r\n# skipped\n\n\"1\", 2 ,+3\n4,5,6", InputFormat::automatic, {}, &names);
  CHECK(names == std::vector<std::string>{"psi", "theta", "phi"});
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].line == 4);
  CHECK(rows[0].values == std::vector<double>{30, 10, 20});
  CHECK(rows[1].line == 7);
  CHECK(rows[1].values == std::vector<double>{1, 2, 3});
  CHECK(rows[1].error.empty());
  CHECK(rows[2].line == 8);
  CHECK(rows[2].values == std::vector<double>{4, 5, 6});
}

TEST_CASE("bad CSV rows keep their place and say what is wrong") {
  const auto rows = parse("a,b\n1,x\n1\n1,2,3\n,2\n1,2\n1,nan\n\"1,2\n");
  REQUIRE(rows.size() == 7);
  CHECK(rows[0].error == "b: not a number: \"x\"");
  CHECK(rows[0].present == std::vector<bool>{true, false});
  CHECK(rows[1].error == "expected 2 fields (a,b), got 1");
  CHECK(rows[2].error == "expected 2 fields (a,b), got 3");
  CHECK(rows[3].error == "a: empty value");
  CHECK(rows[4].error.empty());
  CHECK(rows[4].line == 6);
  CHECK(rows[5].error == "b: not a finite number: \"nan\"");
  CHECK(rows[6].error == "unterminated quoted field");
}

TEST_CASE("TSV and whitespace input; headerless input with --columns") {
  CHECK(parse("a\tb\n1\t2\n")[0].values == std::vector<double>{1, 2});
  CHECK(parse("a b\n  1   2  \n")[0].values == std::vector<double>{1, 2});
  std::vector<std::string> names;
  const auto rows = parse("1,2\n3,4\n", InputFormat::csv, {"x", "y"}, &names);
  CHECK(names == std::vector<std::string>{"x", "y"});
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].line == 1);
  CHECK(rows[1].values == std::vector<double>{3, 4});
}

TEST_CASE("bad headers are errors") {
  CHECK_THROWS_WITH(parse("a,a\n1,2\n"), Contains("column \"a\" appears twice"));
  CHECK_THROWS_WITH(parse("30,10\n1,2\n"), Contains("\"30\" is not a column name (no header row?"));
  CHECK_THROWS_WITH(parse("a,,b\n"), Contains("empty column name"));
  CHECK_THROWS_AS(parse(""), EmptyInput);
  CHECK_THROWS_AS(parse("# only a comment\n\n"), EmptyInput);
  CHECK(parse("a,b\n").empty());  // header only: no rows, not an error
  CHECK_THROWS_WITH(parse("{\"a\":1}\n", InputFormat::automatic, {"a"}), Contains("--columns is for delimited"));
}

TEST_CASE("NDJSON: keys of the first object are the columns; wrong types are row errors") {
  std::vector<std::string> names;
  const auto rows = parse(
      "{\"psi\":30,\"theta\":10}\n"
      "{\"theta\":2,\"psi\":1}\n"
      "{\"psi\":\"5\",\"theta\":1}\n"
      "{\"psi\":null,\"theta\":1}\n"
      "{\"psi\":{\"a\":1},\"theta\":1}\n"
      "{\"psi\":[1],\"theta\":1}\n"
      "{\"psi\":1}\n"
      "{\"psi\":1,\"theta\":2,\"phi\":3}\n"
      "{\"psi\":1,\"theta\":2,\"psi\":3}\n"
      "{\"psi\":1,\"theta\":\n"
      "[1,2]\n"
      "{\"psi\":1,\"theta\":2} x\n"
      "{\"psi\":true,\"theta\":2}\n"
      "{\"psi\":1e400,\"theta\":2}\n",
      InputFormat::automatic, {}, &names);
  CHECK(names == std::vector<std::string>{"psi", "theta"});
  REQUIRE(rows.size() == 14);
  CHECK(rows[0].error.empty());
  CHECK(rows[1].values == std::vector<double>{1, 2});  // key order does not matter
  CHECK(rows[2].error == "psi: expected a number, got a string");
  CHECK(rows[3].error == "psi: expected a number, got null");
  CHECK(rows[4].error == "psi: expected a number, got an object");
  CHECK(rows[5].error == "psi: expected a number, got an array");
  CHECK(rows[6].error == "missing key theta");
  CHECK_THAT(rows[7].error, Contains("unknown key \"phi\""));
  CHECK(rows[8].error == "key \"psi\" appears twice");
  CHECK_THAT(rows[9].error, Contains("not valid JSON"));
  CHECK(rows[10].error == "not a JSON object but an array");
  CHECK_THAT(rows[11].error, Contains("not valid JSON"));  // trailing junk
  CHECK(rows[12].error == "psi: expected a number, got a boolean");
  CHECK_THAT(rows[13].error, Contains("psi: not a finite number"));
  CHECK(rows[13].line == 14);
}

TEST_CASE("a JSON array streams element by element, with line numbers") {
  const auto rows = parse("[\n  {\"a\": 1,\n   \"b\": 2},\n  {\"a\": 3, \"b\": \"x\"},\n  {\"b\": 6, \"a\": 5}\n]\n");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].line == 2);
  CHECK(rows[0].values == std::vector<double>{1, 2});
  CHECK(rows[1].line == 4);
  CHECK(rows[1].error == "b: expected a number, got a string");
  CHECK(rows[2].values == std::vector<double>{5, 6});
  CHECK_THROWS_WITH(parse("[]"), Contains("no elements"));
}

TEST_CASE("a broken JSON array fails after the rows it could read") {
  TempInput in("[{\"a\":1},{\"a\":2}");
  auto src = open_batch(in.fd(), InputFormat::automatic, {});
  double v[1];
  bool p[1];
  RowStatus st;
  REQUIRE(src->next(v, p, st));
  CHECK(v[0] == 1);
  REQUIRE(src->next(v, p, st));
  CHECK(v[0] == 2);
  CHECK_THROWS_WITH(src->next(v, p, st), Contains("the JSON array is not closed"));
  CHECK_THROWS_WITH(parse("[{\"a\":1} {\"a\":2}]"), Contains("expected ',' or ']'"));
  CHECK_THROWS_WITH(parse("[{\"a\":1}] junk"), Contains("content after the end of the JSON array"));
}

TEST_CASE("a 3 MB line is read whole") {
  std::string big = "a,b\n" + std::string(3'000'000, ' ') + "1,2\n3,4\n";
  const auto rows = parse(big);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].values == std::vector<double>{1, 2});
  CHECK(rows[1].line == 3);
}

TEST_CASE("sweeps: the product, last fastest") {
  auto src = open_sweeps({"x", "y"}, {parse_sweep("0:1:1"), parse_sweep("10:30:10")});
  const auto rows = read_all(*src);
  REQUIRE(rows.size() == 6);
  CHECK(rows[0].values == std::vector<double>{0, 10});
  CHECK(rows[2].values == std::vector<double>{0, 30});
  CHECK(rows[3].values == std::vector<double>{1, 10});
  CHECK(rows[5].line == 6);
  CHECK(src->unit() == "row");
  auto one = open_sweeps({}, {});
  CHECK(read_all(*one).size() == 1);
}

namespace {

// A toy stage: (x, y) -> (x, y, x * y); a row with y < 0 fails.  It counts
// the rows each thread finished.
struct Product final : RowStage {
  std::vector<std::string> names = {"x", "y", "xy"};
  std::shared_ptr<std::map<std::thread::id, int>> by_thread = std::make_shared<std::map<std::thread::id, int>>();
  std::shared_ptr<std::mutex> m = std::make_shared<std::mutex>();
  const std::vector<std::string>& columns() const override { return names; }
  std::unique_ptr<RowStage> clone() const override { return std::make_unique<Product>(*this); }
  void apply(const double* in, const bool* inp, double* out, bool* outp, RowStatus& st) override {
    {
      std::lock_guard<std::mutex> lock(*m);
      ++(*by_thread)[std::this_thread::get_id()];
    }
    out[0] = in[0], out[1] = in[1], outp[0] = inp[0], outp[1] = inp[1];
    if (st.error.empty() && in[1] < 0) st.error = "y < 0";
    out[2] = in[0] * in[1];
    outp[2] = st.error.empty();
  }
};

}  // namespace

TEST_CASE("read_ahead with a stage: the rows finished in order, the work shared by both threads") {
  std::string text = "x,y\n";
  const int rows = 3 * 4096 + 17;  // four batches: two for each thread
  for (int k = 0; k < rows; ++k) text += fmt::format("{},{}\n", k, k % 1000 == 7 ? -1 : 2);
  text += "bad,2\n";
  TempInput in(text);
  auto stage = std::make_unique<Product>();
  const auto counts = stage->by_thread;
  auto src = read_ahead(open_batch(in.fd(), InputFormat::automatic, {}), false, std::move(stage));
  CHECK(src->columns() == std::vector<std::string>{"x", "y", "xy"});
  const auto got = read_all(*src);
  REQUIRE(got.size() == static_cast<std::size_t>(rows + 1));
  for (int k = 0; k < rows; ++k) {
    const Row& r = got[static_cast<std::size_t>(k)];
    const bool bad = k % 1000 == 7;
    REQUIRE(r.line == static_cast<std::uint64_t>(k + 2));
    REQUIRE(r.values[0] == k);
    REQUIRE(r.error == (bad ? "y < 0" : ""));
    if (!bad) REQUIRE(r.values[2] == 2.0 * k);
    REQUIRE(r.present[2] == !bad);
  }
  CHECK(got.back().error == "x: not a number: \"bad\"");
  CHECK_FALSE(got.back().present[2]);
  REQUIRE(counts->size() == 2);  // the reader and this thread
  for (const auto& [id, n] : *counts) CHECK(n >= 4096);
}
