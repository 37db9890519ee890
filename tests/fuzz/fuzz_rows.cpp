// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes every batch input path through the whole engine: the bytes become
// a file, read in the format the first byte picks (or detected), through a
// toy command (s = a + b) in record mode.  Nothing may crash, leak or
// overflow, and the output and the messages must be the same bytes with one
// thread and with three (chunks of 64 bytes, so that lines and JSON
// elements cross them).
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "aeroframe/error.hpp"
#include "aeroframe/io/engine.hpp"

using namespace aeroframe::io;

namespace {

std::string slurp(int fd) {
  std::string s;
  lseek(fd, 0, SEEK_SET);
  char buf[4096];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0) s.append(buf, static_cast<std::size_t>(n));
  return s;
}

Spec toy(const Known&) {
  Spec s;
  const In a = s.input(angle("a")), b = s.input(plain("b"));
  const Out sum = s.output(angle("s", Wrap::pm180));
  s.kernel = [=](RowRef r) {
    if (r[b] < 0) throw aeroframe::Error("b is negative");
    r[sum] = r[a] + r[b];
  };
  return s;
}

// One run: status, then stdout, then stderr.
std::string run_once(const uint8_t* data, size_t size, InputFormat format, bool headerless, int threads) {
  const int in = memfd_create("rows", 0), out = memfd_create("out", 0), err = memfd_create("err", 0);
  if (in < 0 || out < 0 || err < 0) std::abort();
  if (size > 1 && write(in, data + 1, size - 1) != static_cast<ssize_t>(size - 1)) std::abort();
  lseek(in, 0, SEEK_SET);
  RunOptions opt;
  opt.input = "-";
  opt.in_fd = in, opt.out_fd = out, opt.err_fd = err;
  opt.input_format = format;
  if (headerless && format != InputFormat::ndjson && format != InputFormat::json) opt.columns = {"a", "b"};
  opt.threads = threads;
  opt.cores = threads;  // as many workers as asked, whatever the machine
  opt.chunk_bytes = 64;
  opt.format = OutputFormat::ndjson;
  std::string status;
  try {
    status = std::to_string(run(toy, {}, opt));
  } catch (const aeroframe::Error& e) {  // a usage error (a bad header, missing columns): a message is right
    status = std::string("usage: ") + e.what();
  }
  std::string all = status + "\n" + slurp(out) + "\n" + slurp(err);
  close(in), close(out), close(err);
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const InputFormat formats[] = {InputFormat::automatic, InputFormat::csv, InputFormat::tsv,
                                 InputFormat::whitespace, InputFormat::ndjson, InputFormat::json};
  const InputFormat format = formats[data[0] % 6];
  const bool headerless = data[0] & 0x80;
  const std::string one = run_once(data, size, format, headerless, 1);
  const std::string three = run_once(data, size, format, headerless, 3);
  if (one != three) std::abort();  // threads change nothing
  return 0;
}
