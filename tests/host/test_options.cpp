// The option tables (incontact/host/options.hpp, train.hpp) are the one source of the docs'
// option lists: each list between its markers equals the table's markdown, so a default or a
// meaning changed in the code without the docs fails here. Each skill option's default, read
// back through its own setter, is SkillOptions{}'s value.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "incontact/host/options.hpp"
#include "incontact/host/train.hpp"

namespace {

namespace host = incontact::host;

// The text between "<!-- BEGIN name -->\n" and "<!-- END name -->" in a docs file. With
// INCONTACT_WRITE_DOCS=1 in the environment the block is first rewritten as `made` (the docs'
// regenerate command: INCONTACT_WRITE_DOCS=1 build/golden/tests/host/test_host_options).
std::string docs_block(const std::string& file, const std::string& name, const std::string& made) {
  const std::string path = std::string(SOURCE_DIR) + "/" + file;
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string begin = "<!-- BEGIN " + name + " -->\n", end = "<!-- END " + name + " -->";
  const std::size_t a = text.find(begin), b = text.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "(no block " + name + " in " + file + ")";
  const char* write = std::getenv("INCONTACT_WRITE_DOCS");
  if (write != nullptr && std::string(write) == "1") {
    text.replace(a + begin.size(), b - a - begin.size(), made);
    std::ofstream(path, std::ios::binary) << text;
    return made;
  }
  return text.substr(a + begin.size(), b - a - begin.size());
}

TEST(Options, TheDocsListTheSkillOptionsOfTheTable) {
  const std::string made = host::options_markdown(host::skill_options());
  EXPECT_EQ(docs_block("docs/method.md", "skill options", made), made);
}

TEST(Options, TheDocsListTheTrainingOptionsOfTheTable) {
  const std::string made = host::options_markdown(host::train_options());
  EXPECT_EQ(docs_block("docs/training.md", "training options", made), made);
}

TEST(Options, EachSkillDefaultReadsBackAsTheCodesDefault) {
  const incontact::SkillOptions defaults{};
  for (const host::OptionInfo& o : host::skill_options()) {
    if (!o.takes_value) continue;  // --paper: a preset
    ASSERT_FALSE(o.fallback.empty()) << o.name;
    // From the paper's form (or, where it agrees with the default, a value changed first).
    incontact::SkillOptions x = incontact::paper_options();
    std::string error;
    ASSERT_TRUE(host::set_skill_option(x, o.name, o.fallback, o.name, error)) << error;
    EXPECT_EQ(host::skill_option_text(x, o.name), host::skill_option_text(defaults, o.name)) << o.name;
  }
  // The fields the texts stand for, compared directly.
  incontact::SkillOptions x = incontact::paper_options();
  std::string error;
  for (const host::OptionInfo& o : host::skill_options()) {
    if (o.takes_value) {
      ASSERT_TRUE(host::set_skill_option(x, o.name, o.fallback, o.name, error)) << error;
    }
  }
  EXPECT_EQ(x.belief, defaults.belief);
  EXPECT_EQ(x.position_integration, defaults.position_integration);
  EXPECT_EQ(x.regression_orientation, defaults.regression_orientation);
  EXPECT_EQ(x.conditioning_radius, defaults.conditioning_radius);
  EXPECT_EQ(x.touch_evidence, defaults.touch_evidence);
  EXPECT_EQ(x.evidence_weight, defaults.evidence_weight);
  EXPECT_EQ(x.measured_contact, defaults.measured_contact);
  EXPECT_EQ(x.contact_clock, defaults.contact_clock);
  EXPECT_EQ(x.touch_wait_fraction, defaults.touch_wait_fraction);
  EXPECT_EQ(x.hold_contact_axes, defaults.hold_contact_axes);
  EXPECT_EQ(x.follow_released_axes, defaults.follow_released_axes);
  EXPECT_EQ(x.mask_pushed_axes, defaults.mask_pushed_axes);
  EXPECT_EQ(x.contact_damping_mass, defaults.contact_damping_mass);
  EXPECT_EQ(x.damp_relative_to_regression, defaults.damp_relative_to_regression);
  EXPECT_EQ(x.settle_rate, defaults.settle_rate);
  EXPECT_EQ(x.settle_speed, defaults.settle_speed);
}

TEST(Options, ARangeErrorGivesThatOptionsRange) {
  incontact::SkillOptions x;
  std::string error;
  EXPECT_FALSE(host::set_skill_option(x, "touch-evidence", "0.5", "--touch-evidence", error));
  EXPECT_EQ(error, "--touch-evidence: 0.5 is out of range [0, 0.5)");
  EXPECT_FALSE(host::set_skill_option(x, "conditioning-radius", "-1", "--conditioning-radius", error));
  EXPECT_EQ(error, "--conditioning-radius: -1 is out of range [0, inf) sd");
  EXPECT_FALSE(host::set_skill_option(x, "contact-clock", "yes", "--contact-clock", error));
  EXPECT_EQ(error, "--contact-clock takes on or off");
  EXPECT_TRUE(host::set_skill_option(x, "evidence-weight", "1", "--evidence-weight", error));
  EXPECT_EQ(x.evidence_weight, 1.0);
}

TEST(Options, NumbersPrintAsTheShortestTextThatReadsBack) {
  EXPECT_EQ(host::number_text(0.02), "0.02");
  EXPECT_EQ(host::number_text(1e-6), "1e-06");
  EXPECT_EQ(host::number_text(2000), "2000");
  EXPECT_EQ(host::number_text(0.1 + 0.2), "0.30000000000000004");
}

}  // namespace
