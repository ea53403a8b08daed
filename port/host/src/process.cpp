#include "incontact/host/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace incontact::host {

namespace {
int exit_code_of(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }
}  // namespace

Process spawn(const std::vector<std::string>& args, const std::string& out_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Process p;
  p.out_path = out_path;
  if (args.empty() || posix_spawn(&p.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) p.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return p;
}

int wait_for(const Process& p) {
  int status = 0;
  if (p.pid < 0 || waitpid(p.pid, &status, 0) != p.pid) return -1;
  return exit_code_of(status);
}

bool try_wait(const Process& p, int& exit_code) {
  int status = 0;
  if (p.pid < 0) {
    exit_code = -1;
    return true;
  }
  const pid_t r = waitpid(p.pid, &status, WNOHANG);
  if (r == 0) return false;
  exit_code = r == p.pid ? exit_code_of(status) : -1;
  return true;
}

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, double> summary(const std::string& text, const std::string& prefix) {
  std::map<std::string, double> values;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream words(line.substr(prefix.size()));
    std::string word;
    while (words >> word) {
      const auto eq = word.find('=');
      if (eq == std::string::npos) continue;
      values[word.substr(0, eq)] = std::atof(word.substr(eq + 1).c_str());
    }
  }
  return values;
}

}  // namespace incontact::host
