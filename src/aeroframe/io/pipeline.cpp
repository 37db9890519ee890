// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/pipeline.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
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

// True when one of the stop signals (stop_signals) is pending on the
// process and `old`, the mask before the pipeline, did not hold it.
bool stop_signal_pending(const sigset_t& stop, const sigset_t& old) {
  sigset_t pending;
  if (sigpending(&pending) != 0) return false;
  for (int sig = 1; sig < NSIG; ++sig)
    if (sigismember(&stop, sig) == 1 && sigismember(&pending, sig) == 1 && sigismember(&old, sig) != 1) return true;
  return false;
}

// Lets the pending stop signal in, so that it ends the process here (or
// runs the program's handler).  Called by the caller holding m with no
// write under way, when every thread holds the stop signals because workers
// write: none can start a write while it acts, so the output ends on a
// whole chunk.
void let_stop_signal_in(const sigset_t& stop, const sigset_t& old) {
  pthread_sigmask(SIG_SETMASK, &old, nullptr);  // delivered now
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
}

// The chunks in flight and what the threads wait for.  Shared with the
// threads, so that a worker left blocked in read(2) keeps it alive.  A
// thread that needs work cuts the next chunk itself, one at a time
// (order_m), and numbers it (pipeline.hpp says why there is no reader).
// The done chunks are written in order by one thread at a time (writing):
// the caller, or with workers_write the worker that finished a chunk when
// it is the next to write.
struct Shared {
  std::shared_ptr<ChunkSource> source;
  std::vector<std::unique_ptr<Chunk>> chunks;
  std::mutex m;       // everything below but the source
  std::mutex order_m; // held while a chunk is cut: the source is read by one thread at a time
  std::condition_variable free_cv;  // the workers wait for a free chunk
  std::condition_variable done_cv;  // the caller waits for the next in order (or a free chunk to handle)
  std::vector<Chunk*> free;
  std::vector<Chunk*> done;  // done[seq % size], null until then
  std::vector<char> cutting;  // cutting[k]: worker k is in cut() (it may wait in read(2))
  std::uint64_t next_seq = 0;
  bool input_over = false, stop = false;
  std::exception_ptr failure;  // from the source (a read error)
  std::exception_ptr thrown;   // from a worker's handler (out of memory): the run stops
  std::uint64_t last_seq = UINT64_MAX;  // the sequence number after the last chunk, once known
  std::uint64_t next_write = 0;  // the next chunk to write
  bool writing = false;          // a thread is writing: the output is its own until then
  bool over = false;             // a write ended the run (abort, a broken input, a closed pipe, an error)
  bool workers_write = false;    // set before the threads start, as are the four below; every thread then holds the stop signals
  // run_pipeline's: used by the caller, and by workers only when they write
  // (from a file, where none is left behind in a read after it returns)
  OrderedWriter* writer = nullptr;
  PipelineResult* result = nullptr;
  sigset_t stop_set{}, old_mask{};  // the stop signals; the mask before the pipeline

  // When workers write: a stop signal waits to be let in by the caller.
  bool stop_signal_held() const { return workers_write && stop_signal_pending(stop_set, old_mask); }

  // True when the next chunk to write is done and may be written now: no
  // thread is writing (it would write it) and the run goes on.
  bool writable() const { return !writing && !over && !stop && !thrown && done[next_write % done.size()]; }

  // Writes the done chunks in order from next_write, unless another thread
  // is writing (it writes them) or the run stopped.  `lock` holds m, and is
  // let go during each write.  A stop signal held meanwhile is let in before
  // the next write (by default it ends the process): here by the caller,
  // left to it by a worker.  A write that ends the run stops the workers.
  void drain(std::unique_lock<std::mutex>& lock, bool caller) {
    const std::size_t n = done.size();
    while (writable()) {
      if (stop_signal_held()) {
        if (!caller) break;
        let_stop_signal_in(stop_set, old_mask);
      }
      Chunk* ready = done[next_write % n];
      done[next_write % n] = nullptr;
      writing = true;
      lock.unlock();
      bool go_on = false;
      try {
        go_on = writer->write(*ready, *result);
      } catch (...) {
        lock.lock();
        writing = false;
        if (!thrown) thrown = std::current_exception();
        over = stop = true;
        free.push_back(ready);
        free_cv.notify_all();
        break;
      }
      lock.lock();
      writing = false;
      ++next_write;
      free.push_back(ready);
      free_cv.notify_one();
      if (!go_on) {
        over = stop = true;
        free_cv.notify_all();
      }
    }
    done_cv.notify_all();
  }

  // Cuts the next chunk into c and numbers it; null at the end of the input,
  // after a read error, or when the run stopped (c is then free again).
  // `k`: the worker cutting (-1: the caller's thread).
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

  // Cuts a chunk into c, handles it and puts it with the done ones (a
  // worker that may write then writes what is next).
  void take(Chunk* c, int k, ChunkHandler& handle) {
    c = cut(c, k);
    if (!c) return;
    if (!handle(*c)) c->stop = true;
    {
      std::unique_lock<std::mutex> lock(m);
      done[c->seq % done.size()] = c;
      // a worker writes what it made (and what is done after it) when it
      // is next: the bytes it formatted are in its own core's cache, and
      // the caller that copied them to write(2) would take them from there
      // (the worker then took 10% longer a chunk, to get them back)
      if (workers_write && k >= 0) drain(lock, false);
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

// The caller's part: writes the done chunks in order, and between writes
// handles chunks itself when `help`.  When the workers write, the
// stop signals are held here too, and one that is pending is let in where
// no write is under way.  Returns true when every chunk the source gave is
// written, false when the run stopped before (abort, a broken input, a
// closed pipe, an exception).
bool write_in_order(Shared& s, bool help, ChunkHandler& here) {
  for (;;) {
    Chunk* mine = nullptr;
    {
      std::unique_lock<std::mutex> lock(s.m);
      for (;;) {
        if (!s.writing && s.stop_signal_held()) let_stop_signal_in(s.stop_set, s.old_mask);
        if (s.writable()) {
          s.drain(lock, true);
          continue;
        }
        if (s.over || s.thrown) return false;
        if (s.next_write == s.last_seq && !s.writing) return true;
        if (help && !s.input_over && !s.free.empty()) {
          mine = s.free.back();
          s.free.pop_back();
          break;
        }
        // a signal held on every thread wakes none: look again now and then
        if (s.workers_write) s.done_cv.wait_for(lock, std::chrono::milliseconds(10));
        else s.done_cv.wait(lock);
      }
    }
    s.take(mine, -1, here);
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
  s->writer = &writer;
  s->result = &result;
  // this thread handles chunks between its writes unless a read may wait
  // (a pipe, a terminal): a written chunk must not wait for the next read
  const bool help = !source->may_block();
  const int started = help ? threads - 1 : threads;
  // from a file the workers write too; from a pipe only this thread does,
  // as it takes the stop signals between its writes, and a worker may be
  // left behind in a read (below)
  s->workers_write = help;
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
  // The stop signals go to this thread only, and only where no write is
  // under way: a signal taken in the middle of a write would end the process
  // there, leaving half a line.  Workers hold them (threads inherit the
  // mask they are started with).  When only this thread writes, it holds
  // them during its writes (write_all); when workers write, it holds them
  // throughout and lets a pending one in between writes (write_in_order).
  sigset_t stop, old;
  stop_signals(stop);
  pthread_sigmask(SIG_BLOCK, &stop, &old);
  s->stop_set = stop;
  s->old_mask = old;
  try {
    for (int k = 0; k < started; ++k) {
      handlers.push_back(std::make_unique<ChunkHandler>(make_handler()));
      workers.emplace_back([s, k, h = handlers.back().get()] { s->worker(k, h); });
    }
    if (!s->workers_write) pthread_sigmask(SIG_SETMASK, &old, nullptr);
    all_written = write_in_order(*s, help, here);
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
  pthread_sigmask(SIG_SETMASK, &old, nullptr);  // every write is over: a held signal is delivered here
  if (thrown) std::rethrow_exception(thrown);
  // a read error after the chunks before it; not when the run stopped
  // earlier (abort, a closed pipe), which threads ahead may have read past
  if (s->failure && all_written) std::rethrow_exception(s->failure);
  return result;
}

}  // namespace aeroframe::io
