#pragma once
// Runs the tubecast binary with arguments (through a shell, 60 s timeout); its exit status and
// its stdout and stderr together.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tc::test {

struct RunResult {
  int status = -1;
  std::string output;
};

// `env`: assignments put before the command, e.g. "TUBECAST_MEMORY_LIMIT=1M".
inline RunResult runTubecast(const std::string& args, const std::string& env = "") {
  RunResult r;
  const std::string cmd = env + (env.empty() ? "" : " ") + "timeout 60 " + TUBECAST_BINARY + " " + args + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

}  // namespace tc::test
