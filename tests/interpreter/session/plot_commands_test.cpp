// PLOT, SHOW, ASHOW, AXES, SPLIT, TEXT and HCOPY at the prompt: the file
// hcopy writes holds the curves of the runs shown, earlier runs labelled by
// number; and every command has its section in docs/commands.md, which
// `help` prints.
#include "interpreter/session/command_table.hpp"
#include "interpreter/plot/gnuplot.hpp"
#include "interpreter/session/help_text.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class PlotCommands : public SessionTest {
 protected:
  void SetUp() override {
    SessionTest::SetUp();
    if (!interp::Gnuplot::find()) GTEST_SKIP() << "gnuplot is not installed";
    setenv("CLYDE_PLOT", "none", 1);
    write("decay.t", "CONTINUOUS SYSTEM decay\nSTATE x\nDER dx\ndx = -k*x\nk: 2\nx: 1\nEND\n");
  }
  static int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  }
};

TEST_F(PlotCommands, ShowOverlaysANewRunOnTheEarlierOnes) {
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.01\nplot x\npar k: 1\nsimu\nshow x\n"
                  "text 'two rates'\nhcopy out/two.svg"))
      << err();
  const std::string svg = read("out/two.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 100);
  EXPECT_EQ(count(svg, "<text>x (run 1)</text>"), 1) << "the earlier run, labelled by number";
  EXPECT_EQ(count(svg, "<text>x</text>"), 1) << "the latest run";
  EXPECT_EQ(count(svg, "<text>two rates</text>"), 1);
}

TEST_F(PlotCommands, AnUnknownPlotModeListsTheChoices) {
  setenv("CLYDE_PLOT", "bogus", 1);
  EXPECT_FALSE(run("syst decay\nsimu 0 1 0.01\nplot x"));
  setenv("CLYDE_PLOT", "none", 1);
  EXPECT_NE(err().find("cmd:3:1: error: CLYDE_PLOT is 'bogus'; it must be window, terminal or none"),
            std::string::npos)
      << err();
}

TEST_F(PlotCommands, PlotAndHcopyAloneRepeatTheirLastArguments) {
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.01\nplot x dx\nhcopy a.svg\npar k: 1\nsimu\nplot\nhcopy")) << err();
  const std::string svg = read("a.svg");
  EXPECT_EQ(count(svg, "<text>x</text>"), 1) << "plot alone drew x and dx again, of the latest run";
  EXPECT_EQ(count(svg, "<text>dx</text>"), 1);
  EXPECT_EQ(count(svg, "(run 1)"), 0) << "plot replaced the panel";
}

TEST_F(PlotCommands, PlotReplacesAndSplitMakesPanels) {
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.01\nsplit 2 1\nplot x\nsplit 2 1 2\nplot dx\nplot x(dx)\n"
                  "hcopy p.svg"))
      << err();
  const std::string svg = read("p.svg");
  EXPECT_EQ(count(svg, "<text>x</text>"), 1);
  EXPECT_EQ(count(svg, "<text>dx</text>"), 0) << "plot replaced the second panel's curve";
  EXPECT_EQ(count(svg, "<text>x(dx)</text>"), 1);
}

TEST_F(PlotCommands, AxesFixTheRange) {
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.01\nplot x\naxes h 0 5 v -1 3\nhcopy a.svg")) << err();
  const std::string svg = read("a.svg");
  // Tick labels of the fixed ranges.
  EXPECT_NE(svg.find("<text> 5</text>"), std::string::npos);
  EXPECT_NE(svg.find("<text> 3</text>"), std::string::npos);
  EXPECT_NE(svg.find("<text>-1</text>"), std::string::npos);
}

TEST_F(PlotCommands, AxisLabelsLegendAndMarksReachTheFile) {
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.01\nplot x\naxes h 't [s]' v 0 2 'x [m]'\n"
                  "legend below\nmark h 0.5 'halfway'\nhcopy a.svg"))
      << err();
  const std::string svg = read("a.svg");
  EXPECT_EQ(count(svg, "<text>t [s]</text>"), 1) << "the label replaces the default t";
  EXPECT_EQ(count(svg, "x [m]</text>"), 1);
  EXPECT_GE(count(svg, "<text>halfway</text>"), 1);  // twice: its white ground, then it
  EXPECT_EQ(count(svg, "<text> 2</text>"), 1) << "the range given with the label";
  // A failed AXES changes nothing: the labels stay.
  EXPECT_FALSE(run("axes v 'y' h 1"));
  ASSERT_TRUE(run("mark\nhcopy b.svg")) << err();
  const std::string after = read("b.svg");
  EXPECT_EQ(count(after, "x [m]</text>"), 1);
  EXPECT_EQ(count(after, "halfway"), 0) << "mark alone removed the mark";
}

TEST_F(PlotCommands, BadPlotsChangeNothing) {
  EXPECT_FALSE(run("plot x"));
  EXPECT_NE(err().find("nothing to plot: no simulation has run yet"), std::string::npos) << err();
  ASSERT_TRUE(run("syst decay\nstore x\nsimu 0 1 0.1\nplot x")) << err();
  EXPECT_FALSE(run("plot dx"));
  EXPECT_NE(err().find("'dx' was not stored in the last run"), std::string::npos) << err();
  EXPECT_FALSE(run("axes h 1 0"));
  EXPECT_FALSE(run("hcopy x.gif"));
  ASSERT_TRUE(run("hcopy ok.svg")) << err();
  EXPECT_NE(read("ok.svg").find("<text>x</text>"), std::string::npos);
}

TEST(CommandReference, EveryCommandHasItsSection) {
  for (const interp::CommandInfo& c : interp::command_table())
    EXPECT_NE(interp::help_section(c.name), "") << c.name << " has no section in docs/commands.md";
  EXPECT_NE(interp::help_section("macro"), "");
  EXPECT_EQ(interp::help_section("nosuch"), "");
  EXPECT_EQ(interp::help_section("simu").rfind("## simu", 0), 0u);
  EXPECT_EQ(interp::help_page("nosuch"), "");
  // For a terminal: an underlined heading, no markup, examples indented
  // without their fences, and the file the examples load after them.
  const std::string simu = interp::help_page("simu");
  EXPECT_EQ(simu.rfind("simu — simulate\n---------------\n", 0), 0u) << simu;
  EXPECT_EQ(simu.find("```"), std::string::npos) << simu;
  EXPECT_EQ(simu.find('`'), std::string::npos) << simu;
  EXPECT_EQ(simu.find("##"), std::string::npos) << simu;
  EXPECT_NE(simu.find("\n    > simu 0 1 0.5\n"), std::string::npos) << simu;
  EXPECT_NE(simu.find("decay.t:\n    CONTINUOUS SYSTEM decay"), std::string::npos) << simu;
  // A section that defines its own file shows it where it stands, once.
  const std::string macro = interp::help_page("macro");
  EXPECT_NE(macro.find("rate.t:\n    MACRO rate k_value\n"), std::string::npos) << macro;
  EXPECT_NE(macro.find("decay.t:"), std::string::npos) << macro;  // rate.t loads it
  EXPECT_EQ(macro.find("rate.t:"), macro.rfind("rate.t:")) << macro;
}

}  // namespace
}  // namespace clyde::test
