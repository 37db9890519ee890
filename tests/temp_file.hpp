// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A temporary file for the engine's tests: written (and rewound) for input,
// read back whole after the engine wrote it through its descriptor.
#pragma once

#include <sys/types.h>
#include <unistd.h>

#include <cstdio>
#include <string>

struct TempFile {
  std::FILE* f = std::tmpfile();
  TempFile() = default;
  /// A file holding `text`, read from its start.
  explicit TempFile(const std::string& text) { write(text); }
  ~TempFile() { std::fclose(f); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  int fd() const { return fileno(f); }
  void write(const std::string& s) {
    std::fwrite(s.data(), 1, s.size(), f);
    std::fflush(f);
    std::rewind(f);
  }
  /// Everything in the file, whatever its descriptor's offset.
  std::string read() const {
    std::string s;
    char buf[4096];
    ssize_t n;
    off_t at = 0;
    while ((n = ::pread(fd(), buf, sizeof buf, at)) > 0) {
      s.append(buf, static_cast<std::size_t>(n));
      at += n;
    }
    return s;
  }
};
