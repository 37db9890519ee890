// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes every batch input path: the bytes become a file, opened with the
// format the first byte picks (or detected), and every row is read.  Each
// row must come back with a line number that increases, and with either no
// error or a non-empty message; nothing may crash, leak or overflow.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/io/source.hpp"

using namespace aeroframe::io;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const InputFormat formats[] = {InputFormat::automatic, InputFormat::csv, InputFormat::tsv,
                                 InputFormat::whitespace, InputFormat::ndjson, InputFormat::json};
  const InputFormat format = formats[data[0] % 6];
  const bool headerless = data[0] & 0x80;
  const int fd = memfd_create("rows", 0);
  if (fd < 0) return 0;
  if (size > 1 && write(fd, data + 1, size - 1) != static_cast<ssize_t>(size - 1)) std::abort();
  lseek(fd, 0, SEEK_SET);
  try {
    std::vector<std::string> columns;
    if (headerless && format != InputFormat::ndjson && format != InputFormat::json) columns = {"a", "b", "c"};
    auto src = open_batch(fd, format, columns, 64);  // small: lines cross and grow the buffer
    const std::size_t n = src->columns().size();
    std::vector<double> v(n + 1);
    std::vector<char> p(n + 1);
    RowStatus st;
    std::uint64_t last = 0;
    while (src->next(v.data(), reinterpret_cast<bool*>(p.data()), st)) {
      if (st.line < last) std::abort();  // rows keep their order
      last = st.line;
      if (!st.error.empty() && st.error.size() > 100000) std::abort();
    }
  } catch (const aeroframe::Error&) {
    // a bad header or a broken JSON array: an error with a message is right
  }
  close(fd);
  return 0;
}
