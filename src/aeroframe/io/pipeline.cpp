// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/pipeline.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace aeroframe::io {

namespace {

// Writes finished chunks in order.
class OrderedWriter {
 public:
  explicit OrderedWriter(const PipelineOutput& o) : o_(o) {}

  // Writes chunk c; false when the run is over (abort, a broken input, a closed pipe).
  bool write(Chunk& c, PipelineResult& r) {
    std::string_view out = c.out.view();
    if (!r.any_record && c.records) {
      out.remove_prefix(std::min(o_.separator, out.size()));
      r.any_record = true;
    }
    r.failed = r.failed || c.failed;
    try {
      if (!out.empty()) write_all(o_.out_fd, out);
    } catch (const BrokenPipe&) {
      r.broken_pipe = true;
      return false;
    }
    std::string err(c.err.view());
    for (const auto& [line, note] : c.notes)  // said once a run, at its first row
      if (o_.note_line && std::find(said_.begin(), said_.end(), note) == said_.end()) {
        said_.push_back(note);
        err += o_.note_line(line, note);
      }
    if (!err.empty()) {
      try {
        write_all(o_.err_fd, err);
      } catch (...) {  // nowhere left to report a failing stderr
      }
    }
    return !c.stop && c.fatal.empty();
  }

 private:
  PipelineOutput o_;
  std::vector<std::string> said_;
};

// The chunks in flight and what the threads wait for.  Shared with the
// threads, so that a worker left blocked in read(2) keeps it alive.  A
// thread that needs work cuts the next chunk itself, one at a time
// (order_m), and numbers it (pipeline.hpp says why there is no reader).
struct Shared {
  std::shared_ptr<ChunkSource> source;
  std::vector<std::unique_ptr<Chunk>> chunks;
  std::mutex m;       // everything below but the source
  std::mutex order_m; // held while a chunk is cut: the source is read by one thread at a time
  std::condition_variable free_cv;  // the workers wait for a free chunk
  std::condition_variable done_cv;  // the writer waits for the next in order (or a free chunk to handle)
  std::vector<Chunk*> free;
  std::vector<Chunk*> done;  // done[seq % size], null until then
  std::vector<char> cutting;  // cutting[k]: worker k is in cut() (it may wait in read(2))
  std::uint64_t next_seq = 0;
  bool input_over = false, stop = false;
  std::exception_ptr failure;  // from the source (a read error)
  std::exception_ptr thrown;   // from a worker's handler (out of memory): the run stops
  std::uint64_t last_seq = UINT64_MAX;  // the sequence number after the last chunk, once known

  // Cuts the next chunk into c and numbers it; null at the end of the input,
  // after a read error, or when the run stopped (c is then free again).
  // `k`: the worker cutting (-1: the writer's thread).
  Chunk* cut(Chunk* c, int k) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (stop || input_over) {
        free.push_back(c);
        return nullptr;
      }
      if (k >= 0) cutting[static_cast<std::size_t>(k)] = 1;
    }
    bool got = false;
    std::exception_ptr error;
    {
      std::lock_guard<std::mutex> order(order_m);
      bool go;
      {
        std::lock_guard<std::mutex> lock(m);
        go = !stop && !input_over;
      }
      try {
        if (go) got = source->next(*c, true);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      if (k >= 0) cutting[static_cast<std::size_t>(k)] = 0;
      // the run stopped while this thread read, or the input ended: the
      // chunk is not handled (a worker left behind must not touch its
      // handler, whose data is gone)
      if (stop || !go) {
        free.push_back(c);
        return nullptr;
      }
      if (got) {
        c->seq = next_seq++;
        return c;
      }
      free.push_back(c);
      failure = error;
      last_seq = next_seq;
      input_over = true;
    }
    done_cv.notify_one();
    free_cv.notify_all();
    return nullptr;
  }

  // Cuts a chunk into c, handles it and hands it to the writer.
  void take(Chunk* c, int k, ChunkHandler& handle) {
    c = cut(c, k);
    if (!c) return;
    if (!handle(*c)) c->stop = true;
    {
      std::lock_guard<std::mutex> lock(m);
      done[c->seq % done.size()] = c;
    }
    done_cv.notify_one();
  }

  // `handle` belongs to run_pipeline's frame: a worker left behind in a
  // read never calls it (cut gives null once stop is set)
  void worker(int k, ChunkHandler* handle) {
    try {
      for (;;) {
        Chunk* c;
        {
          std::unique_lock<std::mutex> lock(m);
          free_cv.wait(lock, [&] { return stop || input_over || !free.empty(); });
          if (stop || input_over) return;
          c = free.back();
          free.pop_back();
        }
        take(c, k, *handle);
      }
    } catch (...) {  // out of a thread it would end the process: the writer rethrows it
      {
        std::lock_guard<std::mutex> lock(m);
        if (!thrown) thrown = std::current_exception();
        stop = true;
      }
      done_cv.notify_one();
      free_cv.notify_all();
    }
  }
};

// The caller's part: writes the chunks in order as they are done, and
// between writes handles chunks itself when `help`.  Returns true when every
// chunk the source gave is written, false when the run stopped before
// (abort, a broken input, a closed pipe, a worker's exception).
bool write_in_order(Shared& s, bool help, ChunkHandler& here, OrderedWriter& writer, PipelineResult& result) {
  const std::size_t n = s.done.size();
  std::uint64_t seq = 0;  // the next chunk to write
  for (;;) {
    Chunk* ready = nullptr;
    Chunk* mine = nullptr;
    {
      std::unique_lock<std::mutex> lock(s.m);
      for (;;) {
        if (s.done[seq % n]) {
          ready = s.done[seq % n];
          s.done[seq % n] = nullptr;
          break;
        }
        if (seq == s.last_seq) return true;
        if (s.thrown) return false;
        if (help && !s.input_over && !s.free.empty()) {
          mine = s.free.back();
          s.free.pop_back();
          break;
        }
        s.done_cv.wait(lock);
      }
    }
    if (mine) {
      s.take(mine, -1, here);
      continue;
    }
    const bool go_on = writer.write(*ready, result);
    ++seq;
    {
      std::lock_guard<std::mutex> lock(s.m);
      s.free.push_back(ready);
    }
    s.free_cv.notify_one();
    if (!go_on) return false;
  }
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

PipelineResult run_pipeline(std::shared_ptr<ChunkSource> source, const std::function<ChunkHandler()>& make_handler,
                            int threads, const PipelineOutput& output, int cores) {
  PipelineResult result;
  OrderedWriter writer(output);
  auto first = std::make_unique<Chunk>();
  ChunkHandler here = make_handler();
  // the first chunk on this thread: a small input starts no thread; unless
  // the input is known to be larger (a file), whose first chunk would keep
  // the other cores waiting
  const bool at_once = threads > 1 && source->many_chunks();
  if (!at_once) {
    if (!source->next(*first, false)) return result;
    if (!here(*first)) first->stop = true;
    source->handled(*first);
    if (!writer.write(*first, result)) return result;
  }
  // more threads than cores would only take the cores from each other
  // (measured with a reader thread: --threads 4 on two cores 15% slower than 2)
  threads = std::min(threads, cores > 0 ? cores : available_cores());
  if (threads <= 1) {
    while (source->next(*first, false)) {
      if (!here(*first)) first->stop = true;
      source->handled(*first);
      if (!writer.write(*first, result)) return result;
    }
    return result;
  }

  auto s = std::make_shared<Shared>();
  s->source = source;
  // this thread handles chunks between its writes unless a read may wait
  // (a pipe, a terminal): a written chunk must not wait for the next read
  const bool help = !source->may_block();
  const int started = help ? threads - 1 : threads;
  // the chunks: one a handler and two more (one done, one being written);
  // when this thread handles one, the workers go on with as many again
  // until it writes, so that none waits for a free chunk (with 64 threads,
  // 63 would wait for its chunk to end)
  const std::size_t n = static_cast<std::size_t>(help ? 2 * threads : threads) + 2;
  s->chunks.push_back(std::move(first));
  for (std::size_t k = 1; k < n; ++k) s->chunks.push_back(std::make_unique<Chunk>());
  for (auto& c : s->chunks) s->free.push_back(c.get());
  s->done.assign(n, nullptr);
  s->cutting.assign(static_cast<std::size_t>(started), 0);
  std::vector<std::thread> workers;
  std::vector<std::unique_ptr<ChunkHandler>> handlers;  // the workers', destroyed here, not by a thread left behind
  bool all_written = false;
  // A write error (a full disk), or an exception from this thread's handler
  // or from starting a thread, is thrown once the threads are stopped: a
  // joinable std::thread left behind would end the process (std::terminate).
  std::exception_ptr thrown;
  try {
    // The stop signals go to this thread only, which holds them while it
    // writes (write_all): a worker that took SIGINT would end the process in
    // the middle of a write, leaving half a line.  Threads inherit the mask
    // they are started with.
    sigset_t stop, old;
    stop_signals(stop);
    pthread_sigmask(SIG_BLOCK, &stop, &old);
    try {
      for (int k = 0; k < started; ++k) {
        handlers.push_back(std::make_unique<ChunkHandler>(make_handler()));
        workers.emplace_back([s, k, h = handlers.back().get()] { s->worker(k, h); });
      }
    } catch (...) {
      pthread_sigmask(SIG_SETMASK, &old, nullptr);
      throw;
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    all_written = write_in_order(*s, help, here, writer, result);
  } catch (...) {
    thrown = std::current_exception();
  }
  // A worker blocked in read(2) of a pipe or a terminal may never come back:
  // it keeps the shared state alive and is left to the process's exit.  The
  // others are joined (their handlers use the caller's data).
  std::vector<char> left;
  {
    std::lock_guard<std::mutex> lock(s->m);
    s->stop = true;
    left = s->cutting;
    if (s->input_over || !source->may_block()) left.assign(left.size(), 0);
    if (!thrown) thrown = s->thrown;
  }
  s->free_cv.notify_all();
  for (std::size_t k = 0; k < workers.size(); ++k) {
    if (left[k]) workers[k].detach();
    else workers[k].join();
  }
  if (thrown) std::rethrow_exception(thrown);
  // a read error after the chunks before it; not when the run stopped
  // earlier (abort, a closed pipe), which threads ahead may have read past
  if (s->failure && all_written) std::rethrow_exception(s->failure);
  return result;
}

}  // namespace aeroframe::io
