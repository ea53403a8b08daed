// Child processes for the commands and tests that run `incontact robot` beside a remote side:
// spawn with the output to a file, wait, and read the `key=value` summary lines back.
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace incontact::host {

struct Process {
  pid_t pid = -1;
  std::string out_path;  // stdout and stderr of the child
};

// args[0] is the executable's path; pid < 0 if it could not be started.
Process spawn(const std::vector<std::string>& args, const std::string& out_path);
// The exit code (128 + signal if killed), -1 if there is no such child.
int wait_for(const Process& p);
// As wait_for if the child has ended; false while it runs.
bool try_wait(const Process& p, int& exit_code);
std::string read_all(const std::string& path);
// This program's own executable (/proc/self/exe), "" if it cannot be read: to start itself again.
std::string self_executable();
// The key=value pairs of the lines starting with `prefix` (numbers; the last line wins).
std::map<std::string, double> summary(const std::string& text, const std::string& prefix);

}  // namespace incontact::host
