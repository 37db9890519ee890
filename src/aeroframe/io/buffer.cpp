// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/buffer.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace aeroframe::io {

void stop_signals(sigset_t& set) {
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
}

void write_all(int fd, std::string_view bytes) {
  // Linux cuts a large write(2) short when a fatal signal arrives during it;
  // with the usual stop signals held until the buffer is out, SIGINT or
  // SIGTERM kills the process between writes, which end on whole lines.
  sigset_t stop, old;
  stop_signals(stop);
  pthread_sigmask(SIG_BLOCK, &stop, &old);
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  int error = 0;
  while (p < end) {
    const ssize_t w = ::write(fd, p, static_cast<std::size_t>(end - p));
    if (w < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    p += w;
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);  // a held signal is delivered here
  if (error == EPIPE) throw BrokenPipe{};
  if (error) throw WriteError(std::string("write error: ") + std::strerror(error));
}

void Writer::flush_lines() {
  const std::string_view all = buf_.view();
  const std::size_t nl = all.rfind('\n');
  if (nl == std::string_view::npos) return;
  write_all(fd_, all.substr(0, nl + 1));
  const std::string rest(all.substr(nl + 1));
  buf_.clear();
  buf_.put(rest);
}

void Writer::flush() {
  if (buf_.empty()) return;
  const std::string_view all = buf_.view();
  buf_.clear();
  write_all(fd_, all);
}

}  // namespace aeroframe::io
