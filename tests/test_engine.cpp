// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/engine.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>
#include "temp_file.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

// A toy command: s = x + y (an angle, wrapped), big = (x > 100); fails when y < 0.
Spec toy_spec() {
  Spec s;
  const In x = s.input(angle("x")), y = s.input(plain("y"));
  const Out sum = s.output(angle("s", Wrap::pm180)), big = s.output(flag("big"));
  s.kernel = [=](RowRef r) {
    if (r[y] < 0) throw aeroframe::Error("y must not be negative");
    r[sum] = r[x] + r[y];
    r[big] = r[x] > 100;
  };
  return s;
}

Planner toy_planner() {
  return [](const Known& known) {
    for (const char* n : {"x", "y"})
      if (!has(known, n)) throw MissingInputs(std::string("missing ") + n);
    return toy_spec();
  };
}

struct Result {
  int status;
  std::string out, err;
};

Result run_toy(const std::string& input, RunOptions opt, std::vector<std::pair<std::string, std::string>> values = {}) {
  TempFile in, out, err;
  in.write(input);
  opt.in_fd = in.fd();
  opt.out_fd = out.fd();
  opt.err_fd = err.fd();
  if (!input.empty() && opt.input.empty()) opt.input = "-";
  const int status = run(toy_planner(), values, opt);
  return {status, out.read(), err.read()};
}

}  // namespace

TEST_CASE("one row from the command line, as a table") {
  RunOptions opt;
  const Result r = run_toy("", opt, {{"x", "170"}, {"y", "20"}});
  CHECK(r.status == 0);
  CHECK(r.out == "x    170\ny    20\ns    -170\nbig  true\n");
  CHECK(r.err.empty());
}

TEST_CASE("sweeps give a streaming table, --fields selects and orders") {
  RunOptions opt;
  opt.fields = {"s", "x"};
  opt.format = OutputFormat::csv;
  const Result r = run_toy("", opt, {{"x", "0:20:10"}, {"y", "1"}});
  CHECK(r.out == "s,x\n1,0\n11,10\n21,20\n");
  opt.fields = {"nope"};
  CHECK_THROWS_WITH(run_toy("", opt, {{"x", "1"}, {"y", "1"}}),
                    Equals("--fields: unknown field \"nope\" (available: x,y,s,big)"));
}

TEST_CASE("units: radians in and out, kernels see degrees") {
  RunOptions opt;
  opt.units.input_radians = opt.units.output_radians = true;
  opt.format = OutputFormat::csv;
  const Result r = run_toy("", opt, {{"x", "3.141592653589793"}, {"y", "0"}});
  CHECK(r.out == "x,y,s,big\n3.141592653589793,0,3.141592653589793,1\n");
}

TEST_CASE("usage errors: a value twice, a bad number, a column also given as option, sweeps with batch") {
  RunOptions opt;
  CHECK_THROWS_WITH(run_toy("", opt, {{"x", "1"}, {"x", "2"}}), Equals("x is given twice"));
  CHECK_THROWS_WITH(run_toy("", opt, {{"x", "1q"}, {"y", "2"}}), Equals("x: not a number: \"1q\""));
  CHECK_THROWS_WITH(run_toy("x,y\n1,2\n", opt, {{"x", "1"}}), Contains("x is given both as a column and as --x"));
  CHECK_THROWS_WITH(run_toy("x\n1\n", opt, {{"y", "0:1:1"}}), Contains("cannot be combined with batch"));
  CHECK_THROWS_WITH(run_toy("x\n1\n", opt, {{"y", "1"}, {"z", "0:2:1"}}), Contains("cannot be combined with batch"));
  CHECK_THROWS_AS(run_toy("", opt, {{"x", "1"}}), MissingInputs);
}

TEST_CASE("command-line constants join every batch row, default output follows the input") {
  RunOptions opt;
  const Result r = run_toy("x\n1\n2\n", opt, {{"y", "10"}});
  CHECK(r.status == 0);
  CHECK(r.out == "x,y,s,big\n1,10,11,0\n2,10,12,0\n");
  const Result j = run_toy("{\"x\":1,\"y\":2}\n", opt);
  CHECK(j.out == "{\"x\":1,\"y\":2,\"s\":3,\"big\":false}\n");
  const Result a = run_toy("[{\"x\":1,\"y\":2},{\"x\":1,\"y\":-2}]", opt);
  CHECK(a.out == "[\n{\"x\":1,\"y\":2,\"s\":3,\"big\":false},\n{\"line\":1,\"error\":\"y must not be negative\"}\n]\n");
  CHECK(a.status == 1);
}

TEST_CASE("a broken JSON array still gives valid JSON output and exit 1") {
  RunOptions opt;
  const Result r = run_toy("[{\"x\":1,\"y\":2},\n{\"x\":1,\"y\":3}", opt);
  CHECK(r.status == 1);
  CHECK(r.out == "[\n{\"x\":1,\"y\":2,\"s\":3,\"big\":false},\n{\"x\":1,\"y\":3,\"s\":4,\"big\":false}\n]\n");
  CHECK_THAT(r.err, Contains("aeroframe: line 2: the JSON array is not closed"));
}

TEST_CASE("no lost rows: each --on-error mode in each input format keeps exactly what it promises") {
  const std::string fmt_name = GENERATE("csv", "tsv", "ws", "ndjson", "json");
  const OnError mode = GENERATE(OnError::record, OnError::skip, OnError::abort);
  const unsigned seed = GENERATE(take(6, random(1u, 1000000u)));
  const int threads = GENERATE(1, 2, 3);  // the threads change nothing
  std::mt19937 rng(seed);
  const int n = seed % 2 ? 40 : 9000;  // 9000: across many chunks (chunk_bytes below)
  std::vector<int> kind(n);  // 0 good, 1 not a number, 2 missing field, 3 kernel error
  std::vector<double> xs(n), ys(n);
  std::ostringstream in;
  const bool json = fmt_name == "ndjson" || fmt_name == "json";
  const char sep = fmt_name == "csv" ? ',' : fmt_name == "tsv" ? '\t' : ' ';
  if (!json) in << "x" << sep << "y\n";
  if (fmt_name == "json") in << "[\n";
  for (int i = 0; i < n; ++i) {
    // the first record (the first line after a header), the last, and others
    // at random are bad: planning never rests on the first record alone
    const bool edge = (i == 0 || i == n - 1) && seed % 3 != 0;
    kind[i] = edge ? 1 + static_cast<int>(seed % 3) : static_cast<int>(rng() % 4 == 0 ? 1 + rng() % 3 : 0);
    xs[i] = static_cast<double>(rng() % 1000) / 8;
    ys[i] = kind[i] == 3 ? -1 : static_cast<double>(rng() % 100);
    std::string xt = std::to_string(xs[i]), yt = std::to_string(ys[i]);
    if (kind[i] == 1) xt = json ? "\"bad\"" : "bad";
    if (json) {
      if (fmt_name == "json" && i) in << ",\n";
      in << "{\"x\":" << xt;
      if (kind[i] != 2) in << ",\"y\":" << yt;
      in << "}";
      if (fmt_name == "ndjson") in << "\n";
    } else {
      in << xt;
      if (kind[i] != 2) in << sep << yt;
      in << "\n";
    }
  }
  if (fmt_name == "json") in << "\n]\n";
  RunOptions opt;
  opt.on_error = mode;
  opt.format = OutputFormat::ndjson;
  opt.threads = threads;
  opt.chunk_bytes = 4096;
  const Result r = run_toy(in.str(), opt);
  std::vector<std::string> lines;
  std::istringstream o(r.out);
  for (std::string l; std::getline(o, l);) lines.push_back(l);
  std::size_t k = 0;
  bool failed = false;
  for (int i = 0; i < n; ++i) {
    if (kind[i] != 0) {
      failed = true;
      if (mode == OnError::abort) break;
      if (mode == OnError::skip) continue;
      REQUIRE(k < lines.size());
      CHECK_THAT(lines[k], Contains("\"error\":"));
      ++k;
      continue;
    }
    REQUIRE(k < lines.size());
    // shortest round-trip is what fmt prints; compare numerically instead of by text
    double x = 0, y = 0, s = 0;
    REQUIRE(std::sscanf(lines[k].c_str(), "{\"x\":%lf,\"y\":%lf,\"s\":%lf", &x, &y, &s) == 3);
    CHECK(x == xs[i]);
    CHECK(y == ys[i]);
    double expect = xs[i] + ys[i];
    if (expect > 180) expect -= 360;
    CHECK(s == expect);
    ++k;
  }
  CHECK(k == lines.size());
  CHECK(r.status == (failed ? 1 : 0));
}

TEST_CASE("a result named as an input replaces it: once in the record, the input in an error record") {
  // y out = |y in| (a canonical form), failing for y > 10
  const Planner plan = [](const Known&) {
    Spec s;
    const In x = s.input(plain("x")), y = s.input(plain("y"));
    const Out z = s.output(plain("z")), y_out = s.output(plain("y"));
    s.kernel = [=](RowRef r) {
      if (r[y] > 10) throw aeroframe::Error("y too big");
      r[z] = r[x] * 2;
      r[y_out] = std::abs(r[y]);
    };
    return s;
  };
  TempFile in, out, err;
  in.write("x,y\n1,-3\n2,11\n");
  RunOptions opt;
  opt.input = "-";
  opt.in_fd = in.fd(), opt.out_fd = out.fd(), opt.err_fd = err.fd();
  CHECK(run(plan, {}, opt) == 1);
  CHECK(out.read() == "x,z,y\n1,2,3\n2,,11\n");
  CHECK(err.read() == "aeroframe: line 3: y too big\n");
}

namespace {

// The toy spec with a batch kernel that runs the row kernel on each row:
// the engine's batching (rows waiting in the worker, computed together,
// written in order) must be invisible.
Planner toy_batch_planner() {
  return [](const Known& known) {
    for (const char* n : {"x", "y"})
      if (!has(known, n)) throw MissingInputs(std::string("missing ") + n);
    Spec s = toy_spec();
    const Kernel one = s.kernel;
    s.batch = [one](std::span<const RowRef> rows, std::span<std::optional<aeroframe::Error>> errors) {
      for (std::size_t i = 0; i < rows.size(); ++i) {
        try {
          one(rows[i]);
        } catch (const aeroframe::Error& e) {
          errors[i] = e;
        }
      }
    };
    return s;
  };
}

Result run_with(const Planner& planner, const std::string& input, RunOptions opt) {
  TempFile in, out, err;
  in.write(input);
  opt.in_fd = in.fd();
  opt.out_fd = out.fd();
  opt.err_fd = err.fd();
  opt.input = "-";
  const int status = run(planner, {}, opt);
  return {status, out.read(), err.read()};
}

}  // namespace

TEST_CASE("a batch kernel changes nothing: the bytes, messages and status of the row kernel") {
  // bad rows of each kind (not a number, out of range, a kernel error, a
  // wrong field count) at every position of a 64-row batch and across
  // batch and chunk edges, a bad first and last row
  std::mt19937_64 g(5);
  for (const char* format : {"csv", "ndjson"}) {
    std::string input = std::string(format) == "csv" ? "x,y\n" : "";
    for (int i = 0; i < 3000; ++i) {
      const int kind = (i == 0 || i == 2999) ? 1 : static_cast<int>(g() % 40);
      const std::string x = kind == 1 ? "q" : kind == 2 ? "400" : std::to_string(static_cast<int>(g() % 300) - 150);
      const std::string y = kind == 3 ? "-1" : std::to_string(static_cast<int>(g() % 50));
      if (std::string(format) == "csv") {
        input += kind == 4 ? x + "\n" : x + "," + y + "\n";
      } else {
        input += kind == 4 ? "{\"x\":" + x + "}\n" : "{\"x\":\"" + x + "\",\"y\":" + y + "}\n";
      }
    }
    for (OnError mode : {OnError::record, OnError::skip, OnError::abort})
      for (int threads : {1, 2}) {
        RunOptions opt;
        opt.on_error = mode;
        opt.threads = threads;
        opt.cores = 2;
        opt.chunk_bytes = 4096;
        const Result a = run_with(toy_planner(), input, opt), b = run_with(toy_batch_planner(), input, opt);
        INFO(format << " mode " << static_cast<int>(mode) << " threads " << threads);
        CHECK(a.status == b.status);
        CHECK(a.out == b.out);
        CHECK(a.err == b.err);
        CHECK(!a.err.empty());
      }
  }
}
