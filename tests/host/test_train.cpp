// host::train_model called as a library (a front end other than `incontact train`): the
// fixture model from the fixture demonstrations byte for byte, the BIC choice, progress lines
// and errors that name the file, line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "incontact/host/train.hpp"

namespace {

namespace fs = std::filesystem;
namespace host = incontact::host;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> button_demos() {
  std::vector<std::string> files;
  std::string error;
  EXPECT_TRUE(host::collect_demo_files({std::string(SOURCE_DIR) + "/fixtures/demos/button"}, files, error)) << error;
  return files;
}

TEST(HostTrain, TheFixtureButtonModelComesOutByteForByte) {
  host::TrainRequest rq;
  rq.demos = button_demos();
  ASSERT_EQ(rq.demos.size(), 4u);
  rq.states = 10;
  std::vector<std::string> lines;
  rq.log = [&lines](const std::string& line) { lines.push_back(line); };
  rq.iterations = false;
  const host::TrainResult r = host::train_model(rq);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.demos, 4);
  EXPECT_EQ(r.chosen, 10);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.contact.size(), 3u);
  EXPECT_TRUE(r.model == read_file(fs::path(SOURCE_DIR) / "fixtures/models/button.model"));
  ASSERT_EQ(lines.size(), 3u);  // demonstrations, training, converged: no iteration lines
  EXPECT_EQ(lines[1], "training 10 states (explicit-duration EM durations)");
}

TEST(HostTrain, WithoutAStateCountTheLowestBicIsChosen) {
  host::TrainRequest rq;
  rq.demos = button_demos();
  rq.demos.resize(2);
  rq.states_min = 2;
  rq.states_max = 3;
  rq.options.max_iterations = 5;
  int iterations = 0;
  rq.log = [&iterations](const std::string& line) { iterations += line.rfind("  iteration", 0) == 0; };
  const host::TrainResult r = host::train_model(rq);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].states, 2);
  EXPECT_EQ(r.candidates[1].states, 3);
  const int lowest = r.candidates[0].summary.bic < r.candidates[1].summary.bic ? 2 : 3;
  EXPECT_EQ(r.chosen, lowest);
  EXPECT_EQ(iterations, 12);  // iterations 0..5 for each state count
  EXPECT_NE(r.model.find("states " + std::to_string(lowest)), std::string::npos) << r.model.substr(0, 200);
}

TEST(HostTrain, ErrorsNameTheFileLineAndColumn) {
  const fs::path dir = fs::path(SCRATCH_DIR);
  fs::create_directories(dir);
  const std::string demo = read_file(button_demos().front());
  std::istringstream in(demo);
  std::ostringstream bad;
  std::string line;
  for (int k = 1; k <= 40 && std::getline(in, line); ++k) {
    if (k == 12) {  // the second column, x, is not a number
      const std::size_t a = line.find(','), b = line.find(',', a + 1);
      line = line.substr(0, a + 1) + "abc" + line.substr(b);
    }
    bad << line << '\n';
  }
  const fs::path path = dir / "bad.csv";
  std::ofstream(path) << bad.str();
  host::TrainRequest rq;
  rq.demos = {path.string()};
  rq.states = 2;
  host::TrainResult r = host::train_model(rq);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("bad.csv:12:"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("column x: not a number 'abc'"), std::string::npos) << r.error;
  EXPECT_TRUE(r.model.empty());

  rq.demos = {(dir / "missing.csv").string()};
  r = host::train_model(rq);
  EXPECT_EQ(r.error, (dir / "missing.csv").string() + ": cannot read");

  std::vector<std::string> files;
  std::string error;
  fs::create_directories(dir / "empty");
  EXPECT_FALSE(host::collect_demo_files({(dir / "empty").string()}, files, error));
  EXPECT_EQ(error, (dir / "empty").string() + ": no .csv files");
}

}  // namespace
