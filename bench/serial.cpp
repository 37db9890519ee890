// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The serial parts of the pipeline, alone: what no number of workers can
// share.  (1) The reader: read(2) of the file and InputReader::next_lines
// cutting it into chunks of whole lines and counting them, as the reader
// thread does.  (2) The writer: write(2) of the output, in the pipeline's
// buffer sizes, to a file.  Prints the nanoseconds per row of each (the
// median of the repeats), for bench/run to set against the workers' share.
//   serial INPUT OUTPUT_BYTES OUTPUT_FILE [REPEAT]
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/input.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: serial INPUT OUTPUT_BYTES OUTPUT_FILE [REPEAT]\n");
    return 2;
  }
  const std::size_t out_bytes = std::strtoull(argv[2], nullptr, 10);
  const int repeat = argc > 4 ? std::atoi(argv[4]) : 7;
  std::vector<double> reader, writer;
  std::uint64_t rows = 0;
  for (int k = 0; k < repeat; ++k) {
    const int fd = ::open(argv[1], O_RDONLY);
    if (fd < 0) return 1;
    auto t0 = std::chrono::steady_clock::now();
    aeroframe::io::InputReader r(fd, std::size_t{1} << 17);  // the engine's chunk size
    aeroframe::io::Chunk c;
    while (r.next_lines(c, true)) {
    }
    reader.push_back(seconds_since(t0));
    rows = r.line() - 2;  // less the header
    ::close(fd);

    const int out = ::open(argv[3], O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0) return 1;
    const std::string buffer(std::size_t{1} << 17, 'x');
    t0 = std::chrono::steady_clock::now();
    for (std::size_t left = out_bytes; left > 0;) {
      const std::size_t n = std::min(left, buffer.size());
      aeroframe::io::write_all(out, std::string_view(buffer.data(), n));
      left -= n;
    }
    writer.push_back(seconds_since(t0));
    ::close(out);
  }
  std::printf("rows %llu reader_ns_per_row %.1f writer_ns_per_row %.1f\n", static_cast<unsigned long long>(rows),
              median(reader) / static_cast<double>(rows) * 1e9, median(writer) / static_cast<double>(rows) * 1e9);
  return 0;
}
