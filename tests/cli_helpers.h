#pragma once
// Running the walksim binary from a test, as a user runs it.
#include <fcntl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <vector>

namespace walksim_test {

inline const std::string kBin = WALKSIM_BINARY;
inline const std::string kSrc = WALKSIM_SOURCE_DIR;

// walksim ARGS, its output discarded; its exit code (-1 if it did not exit).
inline int run(const std::string& args) {
  const int rc = std::system((kBin + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// walksim ARGS: its exit code and what it wrote on stderr (stdout too with `and_stdout`).
inline std::pair<int, std::string> runCapturing(const std::string& args, bool and_stdout = false) {
  const auto f = std::filesystem::temp_directory_path() / ("walksim-captured-" + std::to_string(::getpid()));
  const int rc = std::system((kBin + " " + args + (and_stdout ? " > " + f.string() + " 2>&1" : " 2> " + f.string() + " > /dev/null")).c_str());
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(f);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

// A fresh, empty folder of this test process: /tmp/walksim-NAME-PID.
inline std::filesystem::path tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("walksim-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// walksim ARGS started in the background, its output discarded; its pid (-1 if it did not start).
inline pid_t start(const std::vector<std::string>& args) {
  std::vector<std::string> all{kBin};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kBin.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// The processes now alive (not zombies) whose command line contains `text`.
inline std::vector<pid_t> processesWith(const std::string& text) {
  std::vector<pid_t> found;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmd(e.path() / "cmdline"), stat(e.path() / "stat");
    std::string line((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    std::string st((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto paren = st.rfind(')');
    const bool zombie = paren != std::string::npos && paren + 2 < st.size() && st[paren + 2] == 'Z';
    if (!zombie && line.find(text) != std::string::npos) found.push_back(std::stoi(name));
  }
  return found;
}

}  // namespace walksim_test
