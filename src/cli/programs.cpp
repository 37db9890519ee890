// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "programs.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>

#include "aeroframe/error.hpp"
#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/engine.hpp"

extern char** environ;

namespace aeroframe::cli {

std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string full = dir + "/" + name;
    struct stat st {};
    if (::stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(full.c_str(), X_OK) == 0) return full;
    start = end + 1;
  }
  return {};
}

std::string file_extension(const std::string& path) {
  const auto slash = path.rfind('/'), dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void check_output_directory(const std::string& option, const std::string& file) {
  const auto slash = file.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : file.substr(0, slash);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw io::UsageError(fmt::format("{} {}: no such directory {}", option, file, dir));
  if (::access(dir.c_str(), W_OK) != 0)
    throw io::UsageError(fmt::format("{} {}: cannot write in {}: {}", option, file, dir, std::strerror(errno)));
}

Child spawn(const std::string& path, const std::vector<std::string>& args, bool capture) {
  int in[2], out[2] = {-1, -1};
  if (::pipe2(in, O_CLOEXEC) != 0) throw Error(fmt::format("cannot make a pipe: {}", std::strerror(errno)));
  if (capture && ::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw Error(fmt::format("cannot make a pipe: {}", std::strerror(errno)));
  }
  std::string name = path.substr(path.rfind('/') + 1);
  std::vector<std::string> copy = args;
  std::vector<char*> argv = {name.data()};
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  if (capture) posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, path.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(in[0]);
  if (capture) ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]);
    if (capture) ::close(out[0]);
    throw Error(fmt::format("cannot run {}: {}", path, std::strerror(rc)));
  }
  return {pid, in[1], out[0]};
}

int wait_for(int pid) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int run_with_input(const std::string& path, const std::vector<std::string>& args, const std::string& input) {
  const Child child = spawn(path, args, false);
  // SIGPIPE is ignored by the whole program (app.cpp): a child that stops
  // reading early is BrokenPipe here; either failure counts only when the
  // child says it succeeded
  std::string write_error;
  try {
    io::write_all(child.to, input);
  } catch (const io::BrokenPipe&) {
    write_error = std::strerror(EPIPE);
  } catch (const io::WriteError& e) {
    write_error = e.what();
  }
  ::close(child.to);
  const int status = wait_for(child.pid);
  if (!write_error.empty() && status == 0)
    throw Error(fmt::format("writing to {}: {}", path.substr(path.rfind('/') + 1), write_error));
  return status;
}

}  // namespace aeroframe::cli
