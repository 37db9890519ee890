// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The input side of the engine: the reader that cuts chunks (input.hpp),
// the columns found before the first row (plan.hpp: read_columns), and the
// parsers of each format (delimited.hpp, json_object.hpp, json_array.hpp),
// every column bound to a slot of its own.
#include "aeroframe/io/input.hpp"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/io/delimited.hpp"
#include "aeroframe/io/json_object.hpp"
#include "aeroframe/io/names.hpp"
#include "aeroframe/io/plan.hpp"
#include "temp_file.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;

namespace {

struct Row {
  std::uint64_t line;
  std::vector<double> values;  // -999 where absent
  std::vector<bool> present;
  std::string error;
};

struct Parsed {
  std::vector<std::string> names;
  std::vector<Row> rows;
  std::string fatal;  // a broken JSON array
};

// Every row of `text`, each column (or key) in the slot of its index, read
// in chunks of `chunk` bytes (small: lines cross the reads).
Parsed parse(const std::string& text, InputFormat f = InputFormat::automatic, std::vector<std::string> cols = {},
             std::size_t chunk = 7) {
  TempFile in(text);
  InputReader reader(in.fd(), chunk);
  Parsed out;
  const InputColumns ic = read_columns(reader, f, cols);
  out.names = ic.names;
  const std::size_t n = ic.names.size();
  std::vector<Target> targets(n);
  std::vector<std::string> labels;
  KeyTable keys;
  for (std::size_t c = 0; c < n; ++c) {
    targets[c].slot = static_cast<int>(c);
    labels.push_back(normalise_name(ic.names[c]));
    keys.exact.push_back({ic.names[c], targets[c], labels[c]});
    keys.required.emplace_back(static_cast<int>(c), labels[c]);
  }
  const bool json = ic.format == InputFormat::ndjson || ic.format == InputFormat::json;
  std::optional<DelimitedParser> dp;
  std::optional<JsonObjectParser> jp;
  if (json) jp.emplace(keys);
  else dp.emplace(ic.format, targets, labels);
  RowData row;
  row.value.assign(n, -999);
  row.present.assign(n, 0);
  auto take = [&](std::uint64_t line) {
    Row r{line, {}, {}, row.error};
    for (std::size_t c = 0; c < n; ++c) {
      r.values.push_back(row.present[c] ? row.value[c] : -999);
      r.present.push_back(row.present[c] != 0);
    }
    out.rows.push_back(r);
  };
  Chunk c;
  if (ic.format == InputFormat::json) {
    while (reader.next_elements(c)) {
      for (const Element& e : c.elements) {
        jp->parse(c.bytes.data() + e.offset, e.length, c.bytes.size() - e.offset, row);
        take(e.line);
      }
      if (!c.fatal.empty()) out.fatal = c.fatal;
    }
    return out;
  }
  while (reader.next_lines(c, false)) {
    std::size_t pos = 0;
    std::string_view line;
    std::uint64_t l = c.first_line;
    for (; next_line(c.text(), pos, line); ++l) {
      if (skippable(line)) continue;
      if (json) jp->parse(line.data(), line.size(), c.bytes.size() - static_cast<std::size_t>(line.data() - c.bytes.data()), row);
      else dp->parse(line, row);
      take(l);
    }
    reader.set_line(l);
  }
  return out;
}

}  // namespace

TEST_CASE("count_newlines: every length and alignment, a run of newlines past the lane counters' 255") {
  std::mt19937 rng(7);
  std::string text(9000, 'x');
  for (char& ch : text) ch = rng() % 5 == 0 ? '\n' : static_cast<char>('a' + rng() % 26);
  const std::string lines(10000, '\n');  // every byte: a lane counter would wrap after 255 blocks
  auto plain = [](const char* p, std::size_t n) {
    std::uint64_t k = 0;
    for (std::size_t i = 0; i < n; ++i) k += p[i] == '\n';
    return k;
  };
  for (std::size_t start = 0; start < 17; ++start)
    for (std::size_t n : {0, 1, 15, 16, 17, 31, 32, 33, 4079, 4080, 4081, 4096, 8191, 8983}) {
      CHECK(count_newlines(text.data() + start, n) == plain(text.data() + start, n));
      CHECK(count_newlines(lines.data() + start, n) == n);
    }
  CHECK(count_newlines(lines.data(), lines.size()) == 10000);
  CHECK(count_newlines("a\nb\n\r\n", 6) == 3);
}

TEST_CASE("next_lines: whole lines across reads, a last line without newline, long lines") {
  TempFile in("abc\r\ndefghijklmnopqrstuvwxyz0123456789\n\nlast");
  InputReader r(in.fd(), 8);  // smaller than a line: the chunk must grow
  Chunk c;
  std::string all;
  while (r.next_lines(c, true)) {
    CHECK((c.text().back() == '\n' || c.text().substr(c.size - 4) == "last"));
    all += c.text();
  }
  CHECK(all == "abc\r\ndefghijklmnopqrstuvwxyz0123456789\n\nlast");
  CHECK(r.line() == 5);  // four lines counted
  std::size_t pos = 0;
  std::string_view l;
  REQUIRE(next_line("abc\r\nx", pos, l));
  CHECK(l == "abc");  // the CR of CRLF is not part of the line
  REQUIRE(next_line("abc\r\nx", pos, l));
  CHECK(l == "x");
  CHECK_FALSE(next_line("abc\r\nx", pos, l));
}

TEST_CASE("next_lines: lines that grow past the reads, each chunk readable past its text by simdjson's padding") {
  std::string text;
  for (int k = 1; k <= 40; ++k) text += std::string(static_cast<std::size_t>(k), static_cast<char>('a' + k % 26)) + "\n";
  text += "end";  // no newline
  TempFile in(text);
  InputReader r(in.fd(), 16);  // the line left over grows past a read: the buffers grow under the chunks
  Chunk c;
  std::string all;
  std::size_t chunks = 0;
  while (r.next_lines(c, true)) {
    ++chunks;
    REQUIRE(c.bytes.size() >= c.offset + c.size + simdjson::SIMDJSON_PADDING);
    all += c.text();
    if (all == text) {  // the last chunk ends where the input does: what follows its text is zeros
      const std::string_view after(c.bytes.data() + c.offset + c.size, simdjson::SIMDJSON_PADDING);
      CHECK(after == std::string(simdjson::SIMDJSON_PADDING, '\0'));
    }
  }
  CHECK(all == text);
  CHECK(chunks >= 20);
  CHECK(r.line() == 42);  // 41 lines read
}

TEST_CASE("more_than_a_chunk: a file with more than a read left, not a pipe") {
  TempFile in(std::string(100, 'x') + "\n");
  InputReader small(in.fd(), 8);
  CHECK(small.more_than_a_chunk());
  InputReader big(in.fd(), 101);
  CHECK_FALSE(big.more_than_a_chunk());  // 101 bytes left: one read takes them
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  InputReader pipe(fds[0], 8);
  CHECK_FALSE(pipe.more_than_a_chunk());  // its length is not known
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST_CASE("CSV with comments, blank lines, BOM, CRLF, quotes and blanks") {
  const auto p = parse("\xEF\xBB\xBF# a comment\n\nPsi, theta ,\"phi\"\r\n30,10,20\r\n# skipped\n\n\"1\", 2 ,+3\n4,5,6");
  CHECK(p.names == std::vector<std::string>{"Psi", "theta", "phi"});  // as written, quotes and blanks off
  REQUIRE(p.rows.size() == 3);
  CHECK(p.rows[0].line == 4);
  CHECK(p.rows[0].values == std::vector<double>{30, 10, 20});
  CHECK(p.rows[1].line == 7);
  CHECK(p.rows[1].values == std::vector<double>{1, 2, 3});
  CHECK(p.rows[1].error.empty());
  CHECK(p.rows[2].line == 8);
  CHECK(p.rows[2].values == std::vector<double>{4, 5, 6});
}

TEST_CASE("bad CSV rows keep their place and say what is wrong") {
  const auto p = parse("a,b\n1,x\n1\n1,2,3\n,2\n1,2\n1,nan\n\"1,2\n");
  const auto& rows = p.rows;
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

TEST_CASE("TSV and whitespace input, headerless input with --columns") {
  CHECK(parse("a\tb\n1\t2\n").rows[0].values == std::vector<double>{1, 2});
  CHECK(parse("a b\n  1   2  \n").rows[0].values == std::vector<double>{1, 2});
  const auto p = parse("1,2\n3,4\n", InputFormat::csv, {"x", "y"});
  CHECK(p.names == std::vector<std::string>{"x", "y"});
  REQUIRE(p.rows.size() == 2);
  CHECK(p.rows[0].line == 1);
  CHECK(p.rows[1].values == std::vector<double>{3, 4});
}

TEST_CASE("headers: any names as written, data is not a header") {
  CHECK(parse("Phi (deg),\"a,b\",,time\n1,2,3,4\n").names ==
        std::vector<std::string>{"Phi (deg)", "a,b", "", "time"});
  CHECK(parse("a,a\n1,2\n").rows[0].values == std::vector<double>{1, 2});  // a repeat: fine until used
  CHECK_THROWS_AS(parse("30,10\n1,2\n"), UsageError);
  CHECK_THROWS_WITH(parse("30,10\n1,2\n"), Contains("is not a header row but data"));
  CHECK_THROWS_WITH(parse("\"a,b\n"), Contains("unterminated"));
  CHECK(parse("").rows.empty());
  CHECK(parse("# only a comment\n\n").names.empty());
  CHECK(parse("a,b\n").rows.empty());  // header only: no rows, not an error
  CHECK_THROWS_WITH(parse("{\"a\":1}\n", InputFormat::automatic, {"a"}), Contains("--columns is for delimited"));
}

TEST_CASE("NDJSON: the keys of the first records are the columns, wrong types are row errors") {
  const auto p = parse(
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
      InputFormat::automatic, {}, 1 << 16);
  // a later record's key (phi) joins the columns: planning sees every key of the first records
  CHECK(p.names == std::vector<std::string>{"psi", "theta", "phi"});
  const auto& rows = p.rows;
  REQUIRE(rows.size() == 14);
  CHECK(rows[0].error == "missing key phi");
  CHECK(rows[1].values[0] == 1);  // key order does not matter
  CHECK(rows[1].values[1] == 2);
  CHECK(rows[2].error == "psi: expected a number, got a string");
  CHECK(rows[3].error == "psi: expected a number, got null");
  CHECK(rows[4].error == "psi: expected a number, got an object");
  CHECK(rows[5].error == "psi: expected a number, got an array");
  CHECK(rows[6].error == "missing key theta,phi");
  CHECK(rows[7].error.empty());
  CHECK(rows[8].error == "key \"psi\" appears twice");
  CHECK_THAT(rows[9].error, Contains("not valid JSON"));
  CHECK(rows[10].error == "not a JSON object but an array");
  CHECK_THAT(rows[11].error, Contains("not valid JSON"));  // trailing junk
  CHECK(rows[12].error == "psi: expected a number, got a boolean");
  CHECK(rows[13].error == "psi: out of the range of a double: \"1e400\"");
  CHECK(rows[13].line == 14);
}

TEST_CASE("a bad first NDJSON record plans nothing wrong") {
  const auto p = parse("{\"psi\":1,\"th\n{\"psi\":1,\"theta\":2}\n", InputFormat::automatic, {}, 1 << 16);
  CHECK(p.names == std::vector<std::string>{"psi", "theta"});
  REQUIRE(p.rows.size() == 2);
  CHECK_THAT(p.rows[0].error, Contains("not valid JSON"));
  CHECK(p.rows[1].error.empty());
}

TEST_CASE("a JSON array streams element by element, with line numbers") {
  const auto p = parse("[\n  {\"a\": 1,\n   \"b\": 2},\n  {\"a\": 3, \"b\": \"x\"},\n  {\"b\": 6, \"a\": 5}\n]\n",
                       InputFormat::automatic, {}, 5);
  const auto& rows = p.rows;
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].line == 2);
  CHECK(rows[0].values == std::vector<double>{1, 2});
  CHECK(rows[1].line == 4);
  CHECK(rows[1].error == "b: expected a number, got a string");
  CHECK(rows[2].values == std::vector<double>{5, 6});
  CHECK(p.fatal.empty());
  CHECK(parse("[]").rows.empty());
}

TEST_CASE("a broken JSON array fails after the rows it could read") {
  const auto p = parse("[{\"a\":1},{\"a\":2}", InputFormat::automatic, {}, 3);
  REQUIRE(p.rows.size() == 2);
  CHECK(p.rows[1].values[0] == 2);
  CHECK_THAT(p.fatal, Contains("the JSON array is not closed"));
  CHECK_THAT(parse("[{\"a\":1} {\"a\":2}]").fatal, Contains("expected ',' or ']'"));
  CHECK_THAT(parse("[{\"a\":1}] junk").fatal, Contains("content after the end of the JSON array"));
  CHECK_THAT(parse("[{\"a\":1},]").fatal, Contains("an array element is missing"));
}

TEST_CASE("a 3 MB line is read whole") {
  std::string big = "a,b\n" + std::string(3'000'000, ' ') + "1,2\n3,4\n";
  const auto p = parse(big, InputFormat::automatic, {}, 1 << 16);
  REQUIRE(p.rows.size() == 2);
  CHECK(p.rows[0].values == std::vector<double>{1, 2});
  CHECK(p.rows[1].line == 3);
}

TEST_CASE("csv_ends_open: a quote opens a field only at its start, \"\" inside is a quote") {
  CHECK(csv_ends_open("a,\"b", false));
  CHECK(csv_ends_open("a,  \"b", false));     // blanks before the quote
  CHECK(csv_ends_open("a,\"b\"\"c", false));  // "" is a quote, the field goes on
  CHECK_FALSE(csv_ends_open("a,\"b\",c", false));
  CHECK_FALSE(csv_ends_open("a,\"\"", false));   // an empty quoted field
  CHECK_FALSE(csv_ends_open("a,b\"c", false));   // a quote inside a field opens nothing
  CHECK_FALSE(csv_ends_open("12\"", false));
  CHECK(csv_ends_open("x", true));               // a line inside the field
  CHECK_FALSE(csv_ends_open("end\",5", true));   // closes it
  CHECK(csv_ends_open("end\",\"again", true));   // closes it and opens another
  CHECK(csv_ends_open("a\"\"b", true));          // "" inside: still open
}

TEST_CASE("extend_csv_record: closed, open at the end, too many lines") {
  const std::string_view text = "1,\"a\nb\nc\",2\nnext\n";
  std::size_t pos = 0;
  std::string_view line;
  REQUIRE(next_line(text, pos, line));
  std::uint64_t added = 0;
  CHECK(extend_csv_record(text, pos, line, added, UINT64_MAX) == QuotedRecord::closed);
  CHECK(line == "1,\"a\nb\nc\",2");
  CHECK(added == 2);
  REQUIRE(next_line(text, pos, line));
  CHECK(line == "next");  // the record after it, whole

  pos = 0;
  REQUIRE(next_line(text, pos, line));
  const std::size_t after_first = pos;
  CHECK(extend_csv_record(text, pos, line, added, 2) == QuotedRecord::too_many_lines);  // it has 3
  CHECK(line == "1,\"a");  // nothing moved
  CHECK(pos == after_first);

  const std::string_view open = "1,\"a\r\nb\r\n";
  pos = 0;
  REQUIRE(next_line(open, pos, line));
  CHECK(extend_csv_record(open, pos, line, added, UINT64_MAX) == QuotedRecord::open_at_end);
  CHECK(line == "1,\"a\r\nb");
  CHECK(added == 1);
  CHECK(pos == open.size());
  const std::string_view no_newline = "1,\"a\nb";
  pos = 0;
  REQUIRE(next_line(no_newline, pos, line));
  CHECK(extend_csv_record(no_newline, pos, line, added, UINT64_MAX) == QuotedRecord::open_at_end);
  CHECK(line == no_newline);
  CHECK(added == 1);
}

TEST_CASE("next_lines with quoted records: no chunk ends inside a quoted field, whatever the reads") {
  // records (by hand): 1 | 2 (three lines) | 3 | 4 (two lines) | # comment "x | 5 | 6 (open to the end)
  const std::string text = "h\n1\n\"2\na\nb\"\n3\n\"4\"\"\n\"\n# comment \"x\n5\n\"6\ny";
  const std::vector<std::string> whole = {"1\n", "\"2\na\nb\"\n", "3\n", "\"4\"\"\n\"\n", "# comment \"x\n", "5\n", "\"6\ny"};
  for (std::size_t read = 1; read <= 12; ++read) {
    TempFile in(text);
    InputReader r(in.fd(), read);
    r.set_quoted_records(true);
    r.peek(2);
    r.skip(2, 1);  // the header
    Chunk c;
    std::string all;
    std::vector<std::uint64_t> first_lines;
    while (r.next_lines(c, true)) {
      const std::string chunk(c.text());
      all += chunk;
      std::string cover;  // the first records, as many bytes as read so far
      for (const auto& w : whole) {
        if (cover.size() >= all.size()) break;
        cover += w;
      }
      INFO("read " << read << " chunk " << chunk);
      CHECK(cover == all);  // the chunk ends where a record ends
      first_lines.push_back(c.first_line);
    }
    CHECK(all == text.substr(2));
    CHECK(r.line() == 13);
    CHECK(first_lines.front() == 2);
  }
}

TEST_CASE("JSON input uses the SIMD kernel of the processor, chosen at run time") {
  // simdjson finds the structure of every JSON text (stage 1) with the best
  // kernel the processor runs, whatever our compiler's baseline
  const std::string k = json_simd_kernel();
  INFO("simdjson's kernel: " << k);
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) CHECK((k == "haswell" || k == "icelake"));
  else if (__builtin_cpu_supports("sse4.2")) CHECK(k == "westmere");
#endif
  CHECK_FALSE(k.empty());
}
