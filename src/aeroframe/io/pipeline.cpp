// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/pipeline.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <condition_variable>
#include <csignal>
#include <deque>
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

// The chunks in flight and the queues between the threads.  Shared with
// the threads, so that a reader left blocked in read(2) keeps it alive.
struct Shared {
  std::shared_ptr<ChunkSource> source;
  std::vector<std::unique_ptr<Chunk>> chunks;
  std::mutex m;
  // one condition each, so that a change wakes only the threads it concerns
  // (on two cores, waking all of them at every chunk cost 15% with four workers)
  std::condition_variable free_cv;  // the reader waits for a free chunk
  std::condition_variable work_cv;  // the workers wait for a cut one
  std::condition_variable done_cv;  // the writer waits for the next in order
  std::vector<Chunk*> free;
  std::deque<Chunk*> work;
  std::vector<Chunk*> done;  // done[seq % size], null until then
  std::uint64_t next_seq = 0;
  bool input_over = false, stop = false;
  std::exception_ptr failure;  // from the reader
  std::uint64_t last_seq = UINT64_MAX;  // the sequence number after the last chunk, once known

  void reader() {
    try {
      for (;;) {
        Chunk* c;
        {
          std::unique_lock<std::mutex> lock(m);
          free_cv.wait(lock, [&] { return stop || !free.empty(); });
          if (stop) return;
          c = free.back();
          free.pop_back();
        }
        const bool got = source->next(*c, true);
        std::lock_guard<std::mutex> lock(m);
        if (!got) {
          free.push_back(c);
          last_seq = next_seq;
          input_over = true;
          work_cv.notify_all();
          done_cv.notify_one();
          return;
        }
        c->seq = next_seq++;
        work.push_back(c);
        work_cv.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      failure = std::current_exception();
      last_seq = next_seq;
      input_over = true;
      work_cv.notify_all();
      done_cv.notify_one();
    }
  }

  void worker(ChunkHandler handle) {
    for (;;) {
      Chunk* c;
      {
        std::unique_lock<std::mutex> lock(m);
        work_cv.wait(lock, [&] { return stop || !work.empty() || input_over; });
        if (stop || work.empty()) return;
        c = work.front();
        work.pop_front();
      }
      if (!handle(*c)) c->stop = true;
      std::lock_guard<std::mutex> lock(m);
      done[c->seq % done.size()] = c;
      done_cv.notify_one();
    }
  }
};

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
  // the first chunk on this thread: a small input starts no thread
  auto first = std::make_unique<Chunk>();
  ChunkHandler here = make_handler();
  if (!source->next(*first, false)) return result;
  if (!here(*first)) first->stop = true;
  source->handled(*first);
  if (!writer.write(*first, result)) return result;
  // more workers than cores would only take the cores from each other and
  // from the reader (measured: --threads 4 on two cores 15% slower than 2)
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
  const std::size_t n = static_cast<std::size_t>(threads) + 2;  // one a worker, one being cut, one being written
  s->chunks.push_back(std::move(first));
  for (std::size_t k = 1; k < n; ++k) s->chunks.push_back(std::make_unique<Chunk>());
  for (auto& c : s->chunks) s->free.push_back(c.get());
  s->done.assign(n, nullptr);
  // The stop signals go to this thread only, which holds them while it
  // writes (write_all): a worker or the reader that took SIGINT would end the
  // process in the middle of a write, leaving half a line.  Threads inherit
  // the mask they are started with.
  sigset_t stop, old;
  stop_signals(stop);
  pthread_sigmask(SIG_BLOCK, &stop, &old);
  std::thread reader([s] { s->reader(); });
  std::vector<std::thread> workers;
  for (int k = 0; k < threads; ++k) workers.emplace_back([s, h = make_handler()] { s->worker(h); });
  pthread_sigmask(SIG_SETMASK, &old, nullptr);

  std::uint64_t seq = 0;
  bool go_on = true;
  while (go_on) {
    Chunk* c = nullptr;
    {
      std::unique_lock<std::mutex> lock(s->m);
      s->done_cv.wait(lock, [&] { return s->done[seq % n] != nullptr || seq == s->last_seq; });
      if (seq == s->last_seq) break;
      c = s->done[seq % n];
      s->done[seq % n] = nullptr;
    }
    go_on = writer.write(*c, result);
    ++seq;
    std::lock_guard<std::mutex> lock(s->m);
    s->free.push_back(c);
    s->free_cv.notify_one();
  }
  {
    std::lock_guard<std::mutex> lock(s->m);
    s->stop = true;
  }
  s->free_cv.notify_all();
  s->work_cv.notify_all();
  for (auto& w : workers) w.join();
  // A reader blocked in read(2) of a pipe or a terminal may never come back:
  // it keeps the shared state alive and is left to the process's exit.
  bool finished;
  {
    std::lock_guard<std::mutex> lock(s->m);
    finished = s->input_over;
  }
  if (finished || !source->may_block()) reader.join();
  else reader.detach();
  if (s->failure) std::rethrow_exception(s->failure);
  return result;
}

}  // namespace aeroframe::io
