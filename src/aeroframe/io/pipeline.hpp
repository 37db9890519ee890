// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The ordered pipeline: chunks of the input are cut one at a time, in
// order, by whichever thread needs work; handlers turn each chunk into
// output bytes on their threads; and the chunks are written in input order,
// one thread at a time, as soon as each one and all before it are done.
//
//   N handler threads: cut chunk k (whole lines, whole JSON elements, or a
//                      range of sweep rows; one thread at a time), then
//                      parse, compute, format it into its own buffers
//   this thread:       one of the N, unless a read may wait (a pipe, a
//                      terminal: a done chunk must not wait for input)
//   the writes:        chunk k's records to stdout, its messages to stderr,
//                      then chunk k+1 ...: from a file, by the thread that
//                      finished chunk k when all before it are written (the
//                      bytes are in its core's cache: copied to write(2) by
//                      another core, they cost the core that formats into
//                      that buffer again 10% more a chunk); from a pipe, by
//                      this thread only
//
// The stop signals (SIGINT, SIGTERM, SIGHUP) end the process only between
// writes: this thread alone takes them, held during its own writes; when
// workers write, every thread holds them and this thread lets a pending one
// in where no write is under way: between the chunks it handles, and every
// 10 ms at most while it waits.
//
// There is no reader thread: on two cores, a reader and a writer of their
// own woke and preempted the workers at every chunk (1800 context
// switches per 1M rows, 35 without them).  A fixed set of chunks
// circulates (2 N + 2 for a file, N + 2 for a pipe), so memory stays flat
// whatever the row count.  The
// first chunk is handled on this thread alone, so that an input that fits
// in one chunk (a one-liner, a few rows) starts no thread; a source that
// knows it holds more (a file, a sweep: ChunkSource::many_chunks) starts
// them at once.  With --on-error abort
// the first bad row in input order ends the output: later chunks, done or
// not, are dropped.
#pragma once

#include <functional>
#include <memory>

#include "aeroframe/io/input.hpp"
#include "aeroframe/io/sink.hpp"

namespace aeroframe::io {

/// Where chunks come from.
class ChunkSource {
 public:
  virtual ~ChunkSource() = default;
  /// Cuts the next chunk; false at the end.  `threaded`: the lines of a
  /// chunk must be counted here (a worker elsewhere needs its first line).
  virtual bool next(Chunk& c, bool threaded) = 0;
  /// After this thread handled chunk c itself (no threads yet).
  virtual void handled(const Chunk&) {}
  /// True when the input is known to hold more than one chunk (a file, a
  /// sweep): the threads start at once, not after the first chunk.
  virtual bool many_chunks() const { return false; }
  /// True when the next read may block forever (a pipe, a terminal): the
  /// caller's thread then only writes, and a thread stopped in a read is
  /// left behind, not joined.
  virtual bool may_block() const { return false; }
};

/// Handles one chunk; false when the run must stop after it (abort).
using ChunkHandler = std::function<bool(Chunk&)>;

struct PipelineOutput {
  int out_fd = 1, err_fd = 2;
  std::size_t separator = 0;  ///< Sink::separator(): dropped from the first record
  /// The message line of a note (Chunk::notes), said the first time it is seen.
  std::function<std::string(std::uint64_t line, const std::string& note)> note_line;
};

struct PipelineResult {
  bool failed = false;       ///< a row failed, or the input broke off
  bool any_record = false;   ///< a record was written
  bool broken_pipe = false;  ///< the reader of our output went away
};

/// The cores this process may run on (its CPU affinity mask), at least 1.
int available_cores();

/// Runs every chunk of `source` through a handler made by `make_handler`
/// (one per thread) and writes them in order, with `threads` handler
/// threads but no more than `cores` (default available_cores()): more would
/// only take the cores from each other.  One: all on this thread.  Throws
/// WriteError, an exception of a handler, or Error from the source (a read
/// error, once the chunks before it are written; not when the run stopped
/// before it), each after every thread is stopped.
PipelineResult run_pipeline(std::shared_ptr<ChunkSource> source,
                            const std::function<ChunkHandler()>& make_handler, int threads,
                            const PipelineOutput& output, int cores = 0);

}  // namespace aeroframe::io
