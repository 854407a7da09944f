// The names a log file gives its variables (engine/logs/names.h).
#include "blockflow/engine/logs/names.h"

#include <gtest/gtest.h>

#include <set>

namespace blockflow {
namespace {

// A valid MATLAB identifier, checked here by its definition (isvarname):
// a letter, then letters, digits and '_', at most 63 characters.
bool IsVarName(const std::string& s) {
  if (s.empty() || s.size() > 63 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_') || c >= 0x80) return false;
  return true;
}

TEST(LogNamesTest, GroupsTheColumnsOfAPortIntoOneSignal) {
  const auto s = GroupSignals({"plant.angles[0]", "plant.angles[1]", "plant.angles[2]", "ctrl.u[0]"});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "plant.angles");
  EXPECT_EQ(s[0].first, 0);
  EXPECT_EQ(s[0].width, 3);
  EXPECT_EQ(s[1].name, "ctrl.u");
  EXPECT_EQ(s[1].first, 3);
  EXPECT_EQ(s[1].width, 1);
}

TEST(LogNamesTest, ColumnsNotOfAPortAreSignalsOfTheirOwn) {
  // Out of order, a gap, no index, a bad index: each its own signal.
  const auto s = GroupSignals({"a.y[1]", "a.y[0]", "b", "c.y[x]", "d.y[0]", "d.y[2]", "[0]"});
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s[0].name, "a.y[1]");
  EXPECT_EQ(s[1].name, "a.y");
  EXPECT_EQ(s[2].name, "b");
  EXPECT_EQ(s[3].name, "c.y[x]");
  EXPECT_EQ(s[4].name, "d.y");
  EXPECT_EQ(s[4].width, 1);
  EXPECT_EQ(s[5].name, "d.y[2]");
  EXPECT_EQ(s[6].name, "[0]");
  for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].first, static_cast<int>(i));
}

TEST(LogNamesTest, MatlabIdentifiersAreWhatASimulinkUserExpects) {
  EXPECT_EQ(MatlabIdentifier("plant.angles"), "plant_angles");
  EXPECT_EQ(MatlabIdentifier("a-b.c d"), "a_b_c_d");
  EXPECT_EQ(MatlabIdentifier("roll/ctrl.u"), "roll_ctrl_u");
  EXPECT_EQ(MatlabIdentifier("a..b"), "a_b");
  EXPECT_EQ(MatlabIdentifier("1st.y"), "x1st_y");
  EXPECT_EQ(MatlabIdentifier("_x"), "x_x");
  EXPECT_EQ(MatlabIdentifier(""), "x");
  EXPECT_EQ(MatlabIdentifier("end"), "xend");
  EXPECT_EQ(MatlabIdentifier("function"), "xfunction");
  EXPECT_EQ(MatlabIdentifier("ending"), "ending");
}

TEST(LogNamesTest, UnicodeAndHostileTextGiveValidIdentifiers) {
  // "θ.ω": each UTF-8 sequence is a run of non-identifier bytes.
  EXPECT_EQ(MatlabIdentifier("\xCE\xB8.\xCF\x89"), "x_");
  EXPECT_EQ(MatlabIdentifier("pl\xC3\xA4nt.y"), "pl_nt_y");
  for (const std::string& text : std::vector<std::string>{"\xCE\xB8.\xCF\x89", "a\nb", "x;delete(y)", "'\"", std::string("a\0b", 3),
                                 "\xFF\xFE", "clear all", "9", "__"})
    EXPECT_TRUE(IsVarName(MatlabIdentifier(text))) << MatlabIdentifier(text);
}

TEST(LogNamesTest, LongNamesAreCutTo63Characters) {
  const std::string long_name(100, 'a');
  EXPECT_EQ(MatlabIdentifier(long_name), std::string(63, 'a'));
  MatlabNames names;
  EXPECT_EQ(names.Unique(long_name), std::string(63, 'a'));
  // The same 63 first characters: a suffix, within 63.
  const std::string second = names.Unique(long_name + "b");
  EXPECT_EQ(second, std::string(61, 'a') + "_2");
  EXPECT_TRUE(IsVarName(second));
}

TEST(LogNamesTest, NamesThatClashAfterManglingAreMadeDistinct) {
  MatlabNames names({"blockflow_run"});
  EXPECT_EQ(names.Unique("a.b"), "a_b");
  EXPECT_EQ(names.Unique("a-b"), "a_b_2");
  EXPECT_EQ(names.Unique("a b"), "a_b_3");
  EXPECT_EQ(names.Unique("a_b_2"), "a_b_2_2");
  EXPECT_EQ(names.Unique("blockflow.run"), "blockflow_run_2");
}

TEST(LogNamesTest, Hdf5LinkNamesEscapeWhatHdf5GivesAMeaning) {
  EXPECT_EQ(Hdf5LinkName("plant.angles"), "plant.angles");
  EXPECT_EQ(Hdf5LinkName("roll/ctrl.u"), "roll%2Fctrl.u");
  EXPECT_EQ(Hdf5LinkName("100%"), "100%25");
  EXPECT_EQ(Hdf5LinkName("."), "%2E");
  EXPECT_EQ(Hdf5LinkName(".."), "%2E.");
  EXPECT_EQ(Hdf5LinkName("t"), "%74");
  EXPECT_EQ(Hdf5LinkName("t.y"), "t.y");
  EXPECT_EQ(Hdf5LinkName(""), "%");
  EXPECT_EQ(Hdf5LinkName(std::string("a\0b", 3)), "a%00b");
}

TEST(LogNamesTest, Hdf5LinkNamesNeverClash) {
  // Texts that a careless escaping would map together.
  const std::vector<std::string> texts = {"a/b", "a%2Fb", "a%b", "a%25b", "t", "%74", "", "%", ".", "%2E",
                                          "..", "%2E.", "/", "%2F"};
  std::set<std::string> links;
  for (const std::string& t : texts) {
    const std::string link = Hdf5LinkName(t);
    EXPECT_EQ(link.find('/'), std::string::npos) << link;
    links.insert(link);
  }
  EXPECT_EQ(links.size(), texts.size());
}

}  // namespace
}  // namespace blockflow
