// Helpers for the CLI tests: run `incontact` as a child process, read files, parse CSV rows.
#pragma once

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sim_cli {

namespace fs = std::filesystem;


inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(INCONTACT_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline fs::path scratch(const std::string& name) {
  fs::path p = fs::path(SCRATCH_DIR) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline std::vector<double> fields(const std::string& line) {
  std::vector<double> v;
  std::size_t b = 0;
  while (b <= line.size()) {
    std::size_t e = line.find(',', b);
    if (e == std::string::npos) e = line.size();
    double x = 0;
    auto r = std::from_chars(line.data() + b, line.data() + e, x);
    EXPECT_EQ(r.ptr, line.data() + e) << line;
    v.push_back(x);
    b = e + 1;
  }
  return v;
}

}  // namespace sim_cli
