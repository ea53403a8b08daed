// `incontact experiment button|handle` from the fixture demonstrations regenerates the committed
// golden files bitwise: the trained model, the traces of condition 3 (button) / the handle run
// in the default, paper and commanded variants (commanded and measured), and the table of every
// condition and variant
// (fixtures/golden/experiments/README.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {
std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_regenerates(const std::string& scene, const std::vector<std::string>& traces) {
  const fs::path out = fs::path(SCRATCH_DIR) / scene;
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path source(SOURCE_DIR);
  const std::string cmd = std::string(INCONTACT_CLI) + " experiment " + scene + " --demos " +
                          (source / "fixtures/demos" / scene).string() + " --out " + out.string() +
                          " --no-plots --quiet > " + (out / "log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(out / "log");
  const fs::path golden = source / "fixtures/golden/experiments" / scene;
  std::vector<std::pair<std::string, std::string>> files = {{scene + ".model", scene + ".model"},
                                                            {"table.csv", "table.csv"}};
  for (const std::string& trace : traces) files.emplace_back("traces/" + trace, trace);
  for (const auto& [made, committed] : files) {
    const std::string expected = read_file(golden / committed);
    ASSERT_FALSE(expected.empty()) << (golden / committed);
    EXPECT_TRUE(expected == read_file(out / made)) << scene << ": " << made << " does not regenerate bitwise";
  }
}
}  // namespace

TEST(ExperimentGolden, ButtonRegeneratesBitwise) {
  expect_regenerates("button", {"3_default.csv", "3_paper.csv", "3_commanded.csv"});
}
TEST(ExperimentGolden, HandleRegeneratesBitwise) {
  expect_regenerates("handle", {"handle_default.csv", "handle_paper.csv", "handle_commanded.csv"});
}
