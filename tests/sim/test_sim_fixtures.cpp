// The committed demonstration fixtures regenerate bit-identically (golden: the bits depend on
// the build flags of the golden preset and on the ODE version, docs/simulator.md).
#include <cstdio>

#include "cli_helpers.hpp"

namespace {

using namespace sim_cli;

// The committed fixtures (fixtures/demos/README.md) come back bit for bit.
void expect_fixture_regenerates(const std::string& scene, int count) {
  const fs::path out = scratch("fixture_" + scene);
  const fs::path fixture = fs::path(SOURCE_DIR) / "fixtures/demos" / scene;
  ASSERT_EQ(run("teach --scene " + scene + " --count " + std::to_string(count) + " --seed 1 --out " + out.string(),
                out / "log"),
            0)
      << read_file(out / "log");
  for (int d = 1; d <= count; ++d) {
    char name[32];
    std::snprintf(name, sizeof name, "demo_%02d.csv", d);
    const std::string committed = read_file(fixture / name);
    ASSERT_FALSE(committed.empty()) << (fixture / name);
    EXPECT_TRUE(committed == read_file(out / name)) << scene << "/" << name << " does not regenerate bit-identically";
  }
  EXPECT_FALSE(fs::exists(fixture / (count < 9 ? "demo_0" + std::to_string(count + 1) + ".csv"
                                               : "demo_" + std::to_string(count + 1) + ".csv")));
}

TEST(SimFixtures, ButtonDemonstrationsRegenerateBitIdentically) { expect_fixture_regenerates("button", 4); }
TEST(SimFixtures, HandleDemonstrationsRegenerateBitIdentically) { expect_fixture_regenerates("handle", 10); }

}  // namespace
