// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// pipeline.hpp: the ordered pipeline alone, with a toy source of numbered
// chunks and a handler that writes each chunk's number after a random
// pause, so that the workers finish out of order.
#include "aeroframe/io/pipeline.hpp"

#include <fmt/format.h>
#include <simdjson.h>
#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <atomic>
#include <string>
#include <thread>

#include "aeroframe/error.hpp"
#include "temp_file.hpp"

using namespace aeroframe::io;
using Catch::Matchers::Equals;

namespace {

// Chunks 0 .. n-1, the number in sweep_begin.  Optionally: throws Error
// when asked for chunk `throw_at`, sets fatal on chunk `fatal_at`, blocks
// reading `block_fd` when asked for chunk `block_at`; `many`: says it holds
// more than one chunk (as a file does), so that the threads start at once.
struct Numbers final : ChunkSource {
  std::uint64_t n, next_ = 0;
  std::uint64_t throw_at = UINT64_MAX, fatal_at = UINT64_MAX, block_at = UINT64_MAX;
  int block_fd = -1;
  bool many = false;
  explicit Numbers(std::uint64_t count, bool many_chunks = false) : n(count), many(many_chunks) {}
  bool next(Chunk& c, bool) override {
    c.reset();
    if (next_ == throw_at) throw aeroframe::Error("read error: the disk is gone");
    if (next_ == block_at) {
      char b;
      while (::read(block_fd, &b, 1) > 0) {
      }
      return false;
    }
    if (next_ >= n) return false;
    c.sweep_begin = next_;
    c.sweep_end = next_ + 1;
    if (next_ == fatal_at) c.fatal = fmt::format("line {}: the input broke", next_);
    ++next_;
    return true;
  }
  bool may_block() const override { return block_fd >= 0; }
  bool many_chunks() const override { return many && n - next_ > 1; }
};

// What the handlers saw, shared by all of them.
struct Seen {
  std::mutex m;
  std::set<std::thread::id> threads;
  std::uint64_t chunks = 0;
};

struct Options {
  std::uint64_t stop_at = UINT64_MAX;    // sets Chunk::stop
  std::uint64_t false_at = UINT64_MAX;   // returns false, and no more
  std::uint64_t failed_at = UINT64_MAX;  // a row failed
  std::uint64_t empty_below = 0;         // chunks before this hold no record
  bool json = false;                     // records as a JSON array's: ",\n{...}"
  int max_sleep_us = 20;
  std::size_t pad = 0;                   // bytes of '#' after each record
};

std::function<ChunkHandler()> handlers(Seen& seen, const Options& o) {
  return [&seen, o] {
    auto rng = std::make_shared<std::mt19937>(std::random_device{}());
    return [&seen, o, rng](Chunk& c) {
      std::uniform_int_distribution<int> pause(0, o.max_sleep_us);
      std::this_thread::sleep_for(std::chrono::microseconds(pause(*rng)));
      const std::uint64_t k = c.sweep_begin;
      {
        std::lock_guard<std::mutex> lock(seen.m);
        seen.threads.insert(std::this_thread::get_id());
        ++seen.chunks;
      }
      if (k >= o.empty_below) {
        c.out.put(o.json ? fmt::format(",\n{{\"n\":{}}}", k) : fmt::format("{}\n", k));
        if (o.pad) c.out.put(std::string(o.pad, '#') + "\n");
        c.records = true;
      }
      if (k % 10 == 3) c.err.put(fmt::format("message {}\n", k));
      if (k == o.failed_at) c.failed = true;
      if (k == o.stop_at) c.stop = true;
      return !c.stop && k != o.false_at;
    };
  };
}

std::string lines(std::uint64_t from, std::uint64_t to) {  // "from\n ... to-1\n"
  std::string s;
  for (std::uint64_t k = from; k < to; ++k) s += fmt::format("{}\n", k);
  return s;
}

std::string messages(std::uint64_t to) {
  std::string s;
  for (std::uint64_t k = 0; k < to; ++k)
    if (k % 10 == 3) s += fmt::format("message {}\n", k);
  return s;
}

}  // namespace

TEST_CASE("run_pipeline: the output in input order, whatever the threads", "[pipeline]") {
  const int threads = GENERATE(1, 2, 3, 8);
  const bool many = GENERATE(false, true);  // the threads start after the first chunk, or at once
  INFO(threads << " threads, at once " << many);
  TempFile out, err;
  Seen seen;
  const PipelineResult r = run_pipeline(std::make_shared<Numbers>(500, many), handlers(seen, {}), threads,
                                        {out.fd(), err.fd(), 0, {}}, threads);
  CHECK(out.read() == lines(0, 500));
  CHECK(err.read() == messages(500));
  CHECK(seen.chunks == 500);
  CHECK(r.any_record);
  CHECK_FALSE(r.failed);
  CHECK_FALSE(r.broken_pipe);
}

TEST_CASE("run_pipeline: every worker thread takes chunks", "[pipeline]") {
  const int threads = GENERATE(2, 3, 8);
  INFO(threads << " threads");
  TempFile out, err;
  Seen seen;
  run_pipeline(std::make_shared<Numbers>(2000), handlers(seen, {}), threads, {out.fd(), err.fd(), 0, {}}, threads);
  CHECK(out.read() == lines(0, 2000));
  // reads that cannot block (a file): this thread handles chunks between its
  // writes, beside threads - 1 workers
  CHECK(seen.threads.count(std::this_thread::get_id()) == 1);
  CHECK(seen.threads.size() == static_cast<std::size_t>(threads));
  // reads that may block (a pipe): this thread only writes after the first
  // chunk, and `threads` workers handle the others
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  auto piped = std::make_shared<Numbers>(2000);
  piped->block_fd = fds[0];  // may_block, never read: block_at is not reached
  Seen seen_piped;
  TempFile out_piped;
  run_pipeline(piped, handlers(seen_piped, {}), threads, {out_piped.fd(), err.fd(), 0, {}}, threads);
  ::close(fds[0]);
  ::close(fds[1]);
  CHECK(out_piped.read() == lines(0, 2000));
  CHECK(seen_piped.threads.count(std::this_thread::get_id()) == 1);
  CHECK(seen_piped.threads.size() == static_cast<std::size_t>(threads) + 1);
  // one thread: this one only
  Seen one;
  TempFile out1;
  run_pipeline(std::make_shared<Numbers>(50), handlers(one, {}), 1, {out1.fd(), err.fd(), 0, {}});
  CHECK(one.threads == std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST_CASE("run_pipeline: from a file the workers write what they made, from a pipe only this thread writes", "[pipeline]") {
  // the writer says each chunk's note (one distinct note a chunk): the thread
  // that says it is the thread that writes the chunk
  std::mutex m;
  std::set<std::thread::id> writers;
  PipelineOutput o;
  o.note_line = [&](std::uint64_t, const std::string& note) {
    std::lock_guard<std::mutex> lock(m);
    writers.insert(std::this_thread::get_id());
    return note + "\n";
  };
  auto make = [] {
    return ChunkHandler([](Chunk& c) {
      std::this_thread::sleep_for(std::chrono::microseconds(50));
      c.out.put(fmt::format("{}\n", c.sweep_begin));
      c.records = true;
      c.notes.emplace_back(c.sweep_begin, fmt::format("chunk {}", c.sweep_begin));
      return true;
    });
  };
  std::string said;
  for (std::uint64_t k = 0; k < 400; ++k) said += fmt::format("chunk {}\n", k);
  TempFile out, err;
  o.out_fd = out.fd();
  o.err_fd = err.fd();
  run_pipeline(std::make_shared<Numbers>(400, true), make, 2, o, 2);
  CHECK(out.read() == lines(0, 400));
  CHECK(err.read() == said);  // in order, whoever wrote
  CHECK(writers.size() == 2);  // the worker wrote chunks too
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  auto piped = std::make_shared<Numbers>(400, true);
  piped->block_fd = fds[0];  // may_block
  writers.clear();
  TempFile out_piped, err_piped;
  o.out_fd = out_piped.fd();
  o.err_fd = err_piped.fd();
  run_pipeline(piped, make, 2, o, 2);
  ::close(fds[0]);
  ::close(fds[1]);
  CHECK(out_piped.read() == lines(0, 400));
  CHECK(err_piped.read() == said);
  CHECK(writers == std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST_CASE("run_pipeline: no more workers than cores, whatever the threads", "[pipeline]") {
  const int cores = GENERATE(1, 2, 3);
  INFO(cores << " cores, 8 threads");
  std::atomic<int> now{0}, most{0};
  auto make = [&] {
    return ChunkHandler([&](Chunk& c) {
      const int n = ++now;
      for (int m = most.load(); n > m && !most.compare_exchange_weak(m, n);) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(300));  // long enough to overlap, if allowed
      c.out.put(fmt::format("{}\n", c.sweep_begin));
      c.records = true;
      --now;
      return true;
    });
  };
  TempFile out, err;
  run_pipeline(std::make_shared<Numbers>(200), make, 8, {out.fd(), err.fd(), 0, {}}, cores);
  CHECK(out.read() == lines(0, 200));
  CHECK(most.load() <= cores);
  CHECK(most.load() >= 1);
}

TEST_CASE("run_pipeline: Chunk::stop ends the output after that chunk", "[pipeline]") {
  const int threads = GENERATE(1, 2, 3, 8);
  const bool many = GENERATE(false, true);
  INFO(threads << " threads, at once " << many);
  for (const std::uint64_t at : {0u, 1u, 137u, 499u}) {
    INFO("stop at " << at);
    TempFile out, err;
    Seen seen;
    Options o;
    o.stop_at = at;
    run_pipeline(std::make_shared<Numbers>(500, many), handlers(seen, o), threads, {out.fd(), err.fd(), 0, {}},
                 threads);
    CHECK(out.read() == lines(0, at + 1));
    CHECK(err.read() == messages(at + 1));
  }
}

// Fixed (found by this test): pipeline.hpp says a ChunkHandler returns "false when the run must
// stop after it (abort)", but run_pipeline ignores the value (only
// Chunk::stop and Chunk::fatal end the run).  The engine's Worker sets
// Chunk::stop whenever it returns false, so the CLI is not affected.
TEST_CASE("run_pipeline: a handler returning false ends the output after that chunk", "[pipeline]") {
  const int threads = GENERATE(1, 3);
  TempFile out, err;
  Seen seen;
  Options o;
  o.false_at = 42;
  run_pipeline(std::make_shared<Numbers>(500), handlers(seen, o), threads, {out.fd(), err.fd(), 0, {}}, threads);
  CHECK(out.read() == lines(0, 43));
}

TEST_CASE("run_pipeline: Chunk::fatal ends the output after that chunk", "[pipeline]") {
  const int threads = GENERATE(1, 2, 3, 8);
  const bool many = GENERATE(false, true);
  INFO(threads << " threads, at once " << many);
  for (const std::uint64_t at : {0u, 211u}) {
    TempFile out, err;
    Seen seen;
    auto src = std::make_shared<Numbers>(500, many);
    src->fatal_at = at;
    run_pipeline(src, handlers(seen, {}), threads, {out.fd(), err.fd(), 0, {}}, threads);
    CHECK(out.read() == lines(0, at + 1));
  }
}

TEST_CASE("run_pipeline: a failing source throws after the chunks before it", "[pipeline]") {
  const int threads = GENERATE(1, 2, 3, 8);
  const bool many = GENERATE(false, true);
  INFO(threads << " threads, at once " << many);
  for (const std::uint64_t at : {0u, 1u, 250u}) {
    INFO("throws at " << at);
    TempFile out, err;
    Seen seen;
    auto src = std::make_shared<Numbers>(500, many);
    src->throw_at = at;
    CHECK_THROWS_WITH(run_pipeline(src, handlers(seen, {}), threads, {out.fd(), err.fd(), 0, {}}, threads),
                      Equals("read error: the disk is gone"));
    CHECK(out.read() == lines(0, at));
  }
}

TEST_CASE("run_pipeline: a write error after threads started is thrown, the threads stopped", "[pipeline]") {
  // a full pipe written without blocking fails with EAGAIN, like a full
  // disk: not on the first chunk (no thread yet) but on a later one
  const int threads = GENERATE(2, 3, 8);
  INFO(threads << " threads");
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  REQUIRE(::fcntl(fds[1], F_SETFL, O_NONBLOCK) == 0);
  TempFile err;
  Seen seen;
  Options o;
  o.max_sleep_us = 0;
  o.pad = 4096;  // each chunk's record is 4 KiB: the 64 KiB pipe is full after a few
  CHECK_THROWS_AS(run_pipeline(std::make_shared<Numbers>(2000), handlers(seen, o), threads, {fds[1], err.fd(), 0, {}}, threads),
                  WriteError);
  ::close(fds[0]);
  ::close(fds[1]);
  CHECK(seen.chunks > 1);
}

TEST_CASE("run_pipeline: a handler's exception on a worker thread is thrown by the caller", "[pipeline]") {
  const int threads = GENERATE(2, 3, 8);
  INFO(threads << " threads");
  std::atomic<bool> thrown{false};
  auto make = [&] {
    return ChunkHandler([&](Chunk& c) {
      // the first chunk (on the caller's thread, before any worker) goes
      // through; a later one throws on whichever thread takes it
      if (c.sweep_begin == 40 && !thrown.exchange(true)) throw std::runtime_error("out of memory, say");
      c.out.put(fmt::format("{}\n", c.sweep_begin));
      c.records = true;
      return true;
    });
  };
  TempFile out, err;
  CHECK_THROWS_WITH(run_pipeline(std::make_shared<Numbers>(500), make, threads, {out.fd(), err.fd(), 0, {}}, threads),
                    Equals("out of memory, say"));
  const std::string written = out.read();
  CHECK(written == lines(0, 40).substr(0, written.size()));  // chunks in order, none from 40 on
  CHECK(written.size() <= lines(0, 40).size());
}

TEST_CASE("run_pipeline: a read error after the run stopped is not thrown, whatever the threads", "[pipeline]") {
  // threads ahead of the writer may read past a chunk that stops the run:
  // what they met there is not the run's (with 2 or more threads it was
  // thrown in up to all of 100 runs)
  const int threads = GENERATE(1, 2, 3, 8);
  INFO(threads << " threads");
  for (int run = 0; run < 20; ++run) {
    TempFile out, err;
    Seen seen;
    auto src = std::make_shared<Numbers>(500);
    src->throw_at = 5;
    Options o;
    o.stop_at = 3;
    o.max_sleep_us = 0;
    PipelineResult r;
    CHECK_NOTHROW(r = run_pipeline(src, handlers(seen, o), threads, {out.fd(), err.fd(), 0, {}}, threads));
    CHECK(out.read() == lines(0, 4));
  }
}

TEST_CASE("run_pipeline: failed and any_record", "[pipeline]") {
  const int threads = GENERATE(1, 3);
  TempFile out, err;
  Seen seen;
  Options o;
  o.failed_at = 77;
  const PipelineResult r = run_pipeline(std::make_shared<Numbers>(100), handlers(seen, o), threads, {out.fd(), err.fd(), 0, {}}, threads);
  CHECK(r.failed);
  CHECK(r.any_record);
  CHECK(out.read() == lines(0, 100));  // a failed row stops nothing
  Options none;
  none.empty_below = 1000;  // no chunk holds a record
  TempFile out2;
  const PipelineResult e = run_pipeline(std::make_shared<Numbers>(100), handlers(seen, none), threads, {out2.fd(), err.fd(), 0, {}}, threads);
  CHECK_FALSE(e.any_record);
  CHECK_FALSE(e.failed);
  CHECK(out2.read().empty());
  TempFile out3;
  const PipelineResult z = run_pipeline(std::make_shared<Numbers>(0), handlers(seen, {}), threads, {out3.fd(), err.fd(), 0, {}}, threads);
  CHECK_FALSE(z.any_record);
  CHECK(out3.read().empty());
}

TEST_CASE("run_pipeline: the separator is dropped from the first record only", "[pipeline]") {
  const int threads = GENERATE(1, 2, 3, 8);
  INFO(threads << " threads");
  const std::uint64_t empty_below = GENERATE(0u, 3u);  // the first chunks may hold no record
  TempFile out, err;
  Seen seen;
  Options o;
  o.json = true;
  o.empty_below = empty_below;
  const PipelineResult r = run_pipeline(std::make_shared<Numbers>(300), handlers(seen, o), threads, {out.fd(), err.fd(), 1, {}}, threads);
  CHECK(r.any_record);
  const std::string body = out.read();
  std::string expect = fmt::format("\n{{\"n\":{}}}", empty_below);
  for (std::uint64_t k = empty_below + 1; k < 300; ++k) expect += fmt::format(",\n{{\"n\":{}}}", k);
  CHECK(body == expect);
  // with the sink's '[' and "\n]\n": a JSON array of the numbers, in order
  const simdjson::padded_string doc("[" + body + "\n]\n");
  simdjson::dom::parser parser;
  simdjson::dom::array a;
  REQUIRE(parser.parse(doc).get_array().get(a) == simdjson::SUCCESS);
  CHECK(a.size() == 300 - empty_below);
  std::uint64_t k = empty_below;
  for (auto e : a) {
    int64_t n = -1;
    CHECK(e["n"].get_int64().get(n) == simdjson::SUCCESS);
    CHECK(n == static_cast<int64_t>(k++));
  }
}

TEST_CASE("run_pipeline: a closed pipe is broken_pipe, not an error", "[pipeline]") {
  std::signal(SIGPIPE, SIG_IGN);  // as the CLI does
  const int threads = GENERATE(1, 2, 8);
  INFO(threads << " threads");
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  ::close(fds[0]);  // nobody reads
  TempFile err;
  Seen seen;
  const PipelineResult r = run_pipeline(std::make_shared<Numbers>(500), handlers(seen, {}), threads, {fds[1], err.fd(), 0, {}}, threads);
  ::close(fds[1]);
  CHECK(r.broken_pipe);
  CHECK(seen.chunks == 1);  // the first chunk's write fails: no thread is started
}

TEST_CASE("run_pipeline: a reader blocked in read(2) is left behind when the run stops", "[pipeline]") {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  auto src = std::make_shared<Numbers>(500);
  src->block_at = 8;  // asks for chunk 8: waits on a pipe nobody writes
  src->block_fd = fds[0];
  TempFile out, err;
  Seen seen;
  Options o;
  o.stop_at = 3;
  const PipelineResult r = run_pipeline(src, handlers(seen, o), 2, {out.fd(), err.fd(), 0, {}});
  CHECK(out.read() == lines(0, 4));
  CHECK_FALSE(r.broken_pipe);
  ::close(fds[1]);  // lets the reader go: its read(2) sees the end
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // fds[0] stays open: the detached reader may still hold it
}
