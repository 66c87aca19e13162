// The session: finding files, macros and their arguments, commands that
// remember their arguments, interrupting a run, and errors that change
// nothing.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "blocks/registry.hpp"
#include "interpreter/text/number_format.hpp"
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

constexpr const char* kDecay =
    "CONTINUOUS SYSTEM Decay\nSTATE x\nDER dx\ndx = -k*x\nk: 2\nx: 1\nEND\n";

class SessionCommands : public SessionTest {};

TEST_F(SessionCommands, FilesAreFoundWhateverTheirCase) {
  write("Decay.t", kDecay);
  EXPECT_TRUE(run("syst decay")) << err();
  EXPECT_TRUE(run("syst DECAY.t")) << err();
  EXPECT_TRUE(run("syst ./Decay")) << err();
}

TEST_F(SessionCommands, ClydePathIsSearchedAfterTheCurrentDirectory) {
  std::filesystem::create_directories(dir() / "lib");
  write("lib/far.t", "CONTINUOUS SYSTEM far\nOUTPUT y\ny = 7\nEND\n");
  EXPECT_FALSE(run("syst far"));
  setenv("CLYDE_PATH", (dir() / "nowhere:" ).string().append((dir() / "lib").string()).c_str(), 1);
  EXPECT_TRUE(run("syst far\nsimu 0 1 1\ndisp y")) << err();
  unsetenv("CLYDE_PATH");
  EXPECT_EQ(out(), "y = 7\n");
}

TEST_F(SessionCommands, MacrosTakeArgumentsAndPassThemOn) {
  write("decay.t", kDecay);
  write("outer.t", "MACRO outer rate\ninner rate 'x.csv'\nEND\n");
  write("inner.t", "MACRO inner k_value file\nsyst decay\nerror 1e-10\npar k: k_value\n"
                   "simu 0 1 0.5\nexport file\nEND\n");
  ASSERT_TRUE(run("outer 3")) << err();
  EXPECT_NEAR(final_value("x"), std::exp(-3.0), 1e-8);
  EXPECT_NE(read("x.csv").find("t,x,dx\n0,1,-3\n"), std::string::npos) << read("x.csv");
  EXPECT_FALSE(run("inner 1 a.csv extra"));
  EXPECT_NE(err().find("the macro inner takes 2 arguments"), std::string::npos) << err();
}

TEST_F(SessionCommands, AMacroArgumentIsEvaluatedWhereTheCallWasWritten) {
  // `inner a` used to recurse without end (a segmentation fault): the
  // argument `a` is the caller's a, not the formal itself.
  write("inner.t", "MACRO inner a\nlet y = a + 1\nEND\n");
  write("outer.t", "MACRO outer a\ninner a*10\nEND\n");
  ASSERT_TRUE(run("let a = 5\ninner a\nwrite y\ninner a+1\nwrite y\nouter 2\nwrite y")) << err();
  EXPECT_EQ(out(), "6\n7\n21\n");
  EXPECT_FALSE(run("let b = 1\ninner q"));
  EXPECT_NE(err().find("the macro argument 'a' = 'q' is not a number"), std::string::npos) << err();
}

TEST_F(SessionCommands, AMissingMacroArgumentIsAnErrorUnlessItHasADefault) {
  write("two.t", "MACRO two a b\nwrite a b\nEND\n");
  EXPECT_FALSE(run("two 1"));
  EXPECT_NE(err().find("cmd:1:6: error: missing argument 'b' of the macro two (two.t:1: MACRO two a b)"),
            std::string::npos)
      << err();
  EXPECT_EQ(out(), "");
  write("dflt.t", "MACRO dflt a b: 2*3\nwrite a b\nEND\n");
  ASSERT_TRUE(run("dflt 1\ndflt 1 5")) << err();
  EXPECT_EQ(out(), "1 6\n1 5\n");
  EXPECT_FALSE(run("macro bad a[sys]: 1"));
  EXPECT_NE(err().find("expected a name, or name: default"), std::string::npos) << err();
}

TEST_F(SessionCommands, TypedValuesAreCheckedWhereTheyAreTyped) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay")) << err();
  const std::pair<const char*, const char*> cases[] = {
      {"simu 0 1 0", "cmd:1:10: error: the store interval must be positive (leave it out for a "
                     "thousandth of the interval), not 0"},
      {"simu 0 1 -0.1", "the store interval must be positive"},
      {"simu 0 1e-320", "cmd:1:8: error: the interval from 0 to 1e-320 is too short to integrate"},
      {"simu 1e300 1e300*(1+1e-15)", "is too short to integrate"},
      {"simu -1e308 1e308", "cmd:1:13: error: the interval from -1e+308 to 1e+308 is too long: its "
                            "length is beyond the largest number"},
      {"error 1e-30", "cmd:1:7: error: a relative tolerance below 1e-15 cannot be met in double "
                      "precision (given 1e-30)"},
      {"error 1e-6 0", "cmd:1:12: error: the tolerance must be positive, not 0"},
      {"par k: 1e-400", "cmd:1:8: error: number too small to represent"},
  };
  for (const auto& [command, message] : cases) {
    EXPECT_FALSE(run(command)) << command;
    EXPECT_NE(err().find(message), std::string::npos) << command << ": " << err();
  }
  ASSERT_TRUE(run("simu 0 1 0.5\nsimu 0 1e-9")) << err();
  EXPECT_FALSE(run("simu cont 2 0"));
  EXPECT_NE(err().find("cmd:1:13: error: the store interval must be positive"), std::string::npos) << err();
  ASSERT_TRUE(run("simu 0 4 0.01"));
  EXPECT_FALSE(run("freq x 3 1"));
  EXPECT_NE(err().find("cmd:1:10: error: T1 must be after T0 (3)"), std::string::npos) << err();
}

TEST_F(SessionCommands, FilesThatCannotBeReadSayWhatWasLookedFor) {
  blocks::register_all();
  write("decay.t", kDecay);
  write("meas.csv", "t,u\n0,1\n1,2\n");
  write("bin.t", std::string("\x7f" "ELF\0\0\x01", 7));
  std::filesystem::create_directory("dir.t");
  const std::pair<const char*, const char*> cases[] = {
      {"import nosuch.csv", "cmd:1:8: error: cannot find the data file 'nosuch.csv' (looked for nosuch.csv in .)"},
      {"list nosuch.t", "cmd:1:6: error: cannot find a file 'nosuch.t' (looked for nosuch.t in .)"},
      {"syst nosuch", "cmd:1:6: error: cannot find a system file 'nosuch' (looked for nosuch and nosuch.t in .)"},
      {"syst dir", "cmd:1:6: error: 'dir.t' is a directory, not a system file"},
      {"list dir.t", "cmd:1:6: error: 'dir.t' is a directory, not a file"},
      {"list bin.t", "cmd:1:6: error: 'bin.t' is not a text file"},
      {"syst decay meas.csv meas.csv", "cmd:1:21: error: another system is named 'meas'; give this one "
                                       "its own name: NAME=meas.csv\n  syst decay meas.csv meas.csv\n"},
      {"syst m=meas.csv m=meas.csv", "cmd:1:17: error: another system is named 'm'; give this one its "
                                     "own name: NAME=meas.csv\n"},
      {"syst ''", "cmd:1:6: error: expected a system file, a block or FILE.csv, not an empty name"},
  };
  for (const auto& [command, message] : cases) {
    EXPECT_FALSE(run(command)) << command;
    EXPECT_NE(err().find(message), std::string::npos) << command << ": " << err();
    EXPECT_EQ(out(), "") << command;
  }
  ASSERT_TRUE(run("syst decay meas.csv\nimport other=meas.csv")) << err();
  EXPECT_FALSE(run("import meas.csv"));
  EXPECT_NE(err().find("cmd:1:8: error: another system is named 'meas'"), std::string::npos) << err();
}

TEST_F(SessionCommands, ARunRefusedBeforeItsFirstStepLeavesTheLatestRun) {
  write("pole.t", "CONTINUOUS SYSTEM pole\nSTATE x\nDER dx\ndx = -x + 1/(x - c)\nc: 0\nx: 1\nEND\n");
  ASSERT_TRUE(run("syst pole\nsimu 0 1 0.5")) << err();
  EXPECT_FALSE(run("par c: 1\nsimu"));
  EXPECT_NE(err().find("(no step was made; the last run stays the latest)"), std::string::npos) << err();
  ASSERT_TRUE(run("disp runs")) << err();
  EXPECT_EQ(out(), "run 1: pole, 0 to 1, dopri45 (rel 1e-06, abs 1e-06)  (latest)\n");
  EXPECT_EQ(results().rows(), 3u);
  ASSERT_TRUE(run("par c: 0\nsimu\ndisp runs")) << err();
  EXPECT_NE(out().find("run 2: pole, 0 to 1, dopri45 (rel 1e-06, abs 1e-06)  (latest)"), std::string::npos) << out();
}

TEST_F(SessionCommands, ExportAndFreqRepeatTheirLastArguments) {
  write("decay.t", kDecay);
  write("rate.t", "MACRO rate file\nexport file x\nEND\n");
  EXPECT_FALSE(run("syst decay\nexport"));  // no last arguments yet
  EXPECT_NE(err().find("missing argument (usage: export FILE [VAR ...])"), std::string::npos) << err();
  ASSERT_TRUE(run("simu 0 1 0.5\nrate 'my run.csv'\nsimu 0 2 1\nexport")) << err();
  EXPECT_EQ(read("my run.csv").substr(0, 8), "t,x\n0,1\n") << read("my run.csv");
  EXPECT_NE(read("my run.csv").find("\n2,"), std::string::npos) << "the second run, written again";
  EXPECT_FALSE(run("freq"));
  EXPECT_NE(err().find("missing argument"), std::string::npos) << err();
}

TEST_F(SessionCommands, AMacroTypedAtThePromptRunsLikeAFile) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("macro twice\nsimu 0 1 1\nsimu\nend\nsyst decay\ntwice")) << err();
  EXPECT_EQ(results().rows(), 2u);
  EXPECT_FALSE(run("end"));
  EXPECT_NE(err().find("END without MACRO"), std::string::npos);
}

TEST_F(SessionCommands, AMacroCallingItselfIsStopped) {
  write("loop.t", "MACRO loop\nloop\nEND\n");
  EXPECT_FALSE(run("loop"));
  EXPECT_NE(err().find("macros nested more than 64 deep (does loop call itself?)"),
            std::string::npos)
      << err();
}

TEST_F(SessionCommands, SimuRemembersItsInterval) {
  write("decay.t", kDecay);
  EXPECT_FALSE(run("syst decay\nsimu"));
  EXPECT_NE(err().find("no simulation to repeat"), std::string::npos);
  ASSERT_TRUE(run("simu 0 2 0.5\npar k: 1\nsimu")) << err();
  EXPECT_EQ(results().rows(), 5u);
  EXPECT_EQ(results().time.back(), 2.0);
}

TEST_F(SessionCommands, ErrorsChangeNothing) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\npar k: 3\nstore x\nerror 1e-9\nalgor bdf")) << err();
  EXPECT_FALSE(run("par k: 1 nonsense: 2"));  // the whole command is refused
  EXPECT_FALSE(run("store x dx nonsense"));
  EXPECT_FALSE(run("error -1"));
  EXPECT_FALSE(run("algor bogus"));
  EXPECT_FALSE(run("simu 0 -1"));
  ASSERT_TRUE(run("par k\nstore\nerror\nalgor")) << err();
  EXPECT_EQ(out(), "k: 3\nstore x\nerror 1e-09 1e-09  (relative, absolute)\nalgor bdf  (variable step)\n");
}

TEST_F(SessionCommands, ExportChecksWhatWasStored) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nstore x\nsimu 0 1 0.5")) << err();
  EXPECT_FALSE(run("export a.csv dx"));
  EXPECT_NE(err().find("'dx' was not stored in the last run"), std::string::npos) << err();
  ASSERT_TRUE(run("export 'with space/a b.csv' t x")) << err();
  EXPECT_EQ(read("with space/a b.csv").substr(0, 8), "t,x\n0,1\n");
}

TEST_F(SessionCommands, AnInterruptStopsTheRunAndKeepsItsResults) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nalgor rk4 1e-6")) << err();
  std::thread stopper([&] {
    while (!session().simulating()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    session().interrupt_flag() = true;
  });
  // An interruption is not an error: it says what was kept.
  EXPECT_TRUE(run("simu 0 1000 0.001")) << err();
  stopper.join();
  EXPECT_EQ(out().rfind("simu: interrupted at t = ", 0), 0u) << out();
  EXPECT_NE(out().find(" points up to there are kept (run 1)\n"), std::string::npos) << out();
  EXPECT_EQ(err(), "");
  // At least the start (a loaded machine may not have stepped in 20 ms).
  ASSERT_GE(results().rows(), 1u);
  EXPECT_LT(results().time.back(), 1000.0);
  ASSERT_TRUE(run("export part.csv")) << err();
}

TEST_F(SessionCommands, HelpComesFromTheCommandTable) {
  ASSERT_TRUE(run("help"));
  for (const char* c : {"syst", "par", "init", "store", "simu", "algor", "error", "disp",
                        "export", "list", "help", "stop", "macro"})
    EXPECT_NE(out().find("  " + std::string(c) + " "), std::string::npos) << c;
  EXPECT_FALSE(run("help simmu"));
  EXPECT_NE(err().find("no command 'simmu' (did you mean 'simu'?)"), std::string::npos);
}

TEST_F(SessionCommands, GetTakesAllOrNothing) {
  write("decay.t", kDecay);
  write("bad.par", "par k: 5\npar nosuch: 1\n");
  write("notpar.par", "par k: 5\nsimu 0 1\n");
  ASSERT_TRUE(run("syst decay\npar k: 3")) << err();
  EXPECT_FALSE(run("get bad"));
  EXPECT_NE(err().find("bad.par:2:5: error: no variable named 'nosuch'"), std::string::npos) << err();
  EXPECT_FALSE(run("get notpar.par"));
  EXPECT_NE(err().find("notpar.par:2:1: error: a parameter file holds only PAR and INIT commands"),
            std::string::npos)
      << err();
  ASSERT_TRUE(run("par k")) << err();
  EXPECT_EQ(out(), "k: 3\n");
}

TEST_F(SessionCommands, ImportedDataIsInterpolatedAndHeld) {
  blocks::register_all();  // `import` is a native block, found through the registry
  write("data.csv", "t,u\n0,0\n1,10\n2,0\n");
  write("bad.csv", "t,u,u\n0,1\n0,x,2\n");
  ASSERT_TRUE(run("syst data.csv\nsimu 0 3 0.25\n")) << err();
  const interp::Results& r = results();
  const int u = r.column_of("u");
  ASSERT_GE(u, 0);
  EXPECT_DOUBLE_EQ(r.at(1, u), 2.5);   // t = 0.25
  EXPECT_DOUBLE_EQ(r.at(6, u), 5.0);   // t = 1.5
  EXPECT_DOUBLE_EQ(r.at(12, u), 0.0);  // t = 3, held after the last row
  EXPECT_FALSE(run("syst bad.csv"));
  EXPECT_NE(err().find("bad.csv:1:5: error: a second column named 'u'"), std::string::npos) << err();
}

// A run refused before its first step is not kept, and leaves the state
// the last kept run ended in: disp shows it, simu cont goes on from it
// (found while fuzzing sessions: both used the refused run's start).
TEST_F(SessionCommands, ARefusedRunLeavesTheLastRunsState) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nsimu 0 1")) << err();
  const double x1 = final_value("x");
  EXPECT_FALSE(run("init x: 1e308\nsimu 0 1"));
  EXPECT_NE(err().find("no step was made; the last run stays the latest"), std::string::npos) << err();
  ASSERT_TRUE(run("disp x")) << err();
  EXPECT_EQ(out(), "x = " + interp::format_number(x1, 10) + "\n");  // as disp writes it
  ASSERT_TRUE(run("simu cont 2")) << err();
  EXPECT_EQ(results().time.front(), 1.0);
  EXPECT_EQ(results().number, 2);
}

TEST_F(SessionCommands, LoopsAndJumpsRunInMacros) {
  write("count.t", "MACRO count n\nlet s = 0\nfor i = 1 to n\nlet s = s + i\nnext i\n"
                   "label twice\nlet s = 2*s\nif s < 100 goto twice\nwrite s\nEND\n");
  ASSERT_TRUE(run("count 4")) << err();
  EXPECT_EQ(out(), "160\n");  // 10, 20, 40, 80, 160
  // Typed alone (at the prompt), a loop has no NEXT to reach.
  EXPECT_FALSE(run("for i = 1 to 3"));
  EXPECT_NE(err().find("cmd:1:1: error: FOR works in macros and command files, where a NEXT can close it"),
            std::string::npos)
      << err();
  EXPECT_FALSE(run("for i = 1 to 3\nwrite i"));
  EXPECT_NE(err().find("cmd:1:1: error: FOR without NEXT"), std::string::npos) << err();
  EXPECT_FALSE(run("next"));
  EXPECT_NE(err().find("cmd:1:1: error: NEXT works in macros and command files, after a FOR"),
            std::string::npos)
      << err();
  // A step too small to change the variable would loop for ever (found
  // while fuzzing sessions).
  write("tiny.t", "MACRO tiny\nfor i = 1 to 2 step 1e-300\nnext i\nEND\n");
  EXPECT_FALSE(run("tiny"));
  EXPECT_NE(err().find("tiny.t:3:1: error: the STEP 1e-300 no longer changes i (at 1): the loop would "
                       "never end"),
            std::string::npos)
      << err();
  // A command file that runs itself stops at the depth limit instead of
  // overflowing the stack (found while fuzzing sessions).
  write("again.t", "write 1\nagain\n");
  EXPECT_FALSE(run("again"));
  EXPECT_NE(err().find("again.t:2:1: error: command files nested more than 64 deep (does 'again.t' run "
                       "itself?)"),
            std::string::npos)
      << err();
  write("nolabel.t", "MACRO nolabel\ngoto nowhere\nEND\n");
  EXPECT_FALSE(run("nolabel"));
  EXPECT_NE(err().find("no label 'nowhere' here"), std::string::npos) << err();
}

TEST_F(SessionCommands, WriteShowsValuesAndRefusesUnknownNames) {
  write("decay.t", kDecay);
  write("say.t", "MACRO say file\nwrite 'file' file out/$file\nEND\n");
  ASSERT_TRUE(run("syst decay\nsimu 0 1 0.5\nlet n = 3\nwrite 'x =' x 'n+1 =' n+1\nsay r.csv")) << err();
  EXPECT_EQ(out(), "x = 0.1353353347 n+1 = 4\nfile r.csv out/r.csv\n");  // default tolerances
  EXPECT_FALSE(run("write xx x"));
  EXPECT_NE(err().find("cmd:1:7: error: 'xx' has no value here (did you mean 'x'?)"), std::string::npos)
      << err();
  EXPECT_EQ(out(), "") << "nothing is written when an item fails";
}

TEST_F(SessionCommands, AMacroCallsArgumentTemplateIsFilledInWhereTheCallStands) {
  // `inner run$i` inside `outer`: $i and $tag are the caller's, not the
  // callee's (whose formal is also named tag).
  write("inner.t", "MACRO inner tag\nwrite 'inner' tag out/$tag.csv\nEND\n");
  write("outer.t", "MACRO outer tag\nlet i = 2\ninner run$i\ninner ${tag}_x\ninner '$tag y'\nEND\n");
  ASSERT_TRUE(run("outer kp100")) << err();
  EXPECT_EQ(out(), "inner run2 out/run2.csv\ninner kp100_x out/kp100_x.csv\ninner kp100 y out/kp100 y.csv\n");
  write("bad.t", "MACRO bad\ninner $nosuch\nEND\n");
  EXPECT_FALSE(run("bad"));
  EXPECT_NE(err().find("bad.t:2:7: error: '$nosuch' names no macro argument or variable"), std::string::npos)
      << err();
}

TEST_F(SessionCommands, StopEndsTheCommands) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\nstop\nsimu 0 1"));
  EXPECT_TRUE(session().stopped());
  EXPECT_EQ(session().results(), nullptr);
}

TEST_F(SessionCommands, TimeIsThereWithoutATimeDeclaration) {
  write("decay.t", kDecay);
  ASSERT_TRUE(run("syst decay\ndisp t")) << err();
  EXPECT_EQ(out(), "t = (not computed yet; run simu)\n");
  ASSERT_TRUE(run("store x t\nsimu 0 2 0.5\ndisp t\nwrite t\nlet h = t/2\nwrite h")) << err();
  EXPECT_EQ(out(), "t = 2\n2\n1\n");
  ASSERT_TRUE(run("export both.csv t x\nplot x(t)\nplot t")) << err();
  EXPECT_EQ(read("both.csv").substr(0, 8), "t,x\n0,1\n");
  EXPECT_FALSE(run("par t: 1"));
  EXPECT_NE(err().find("cmd:1:5: error: 't' is the time, which 'par' does not take"), std::string::npos)
      << err();
  EXPECT_FALSE(run("freq t"));
  // A variable named t is that variable, not the time.
  write("temp.t", "CONTINUOUS SYSTEM temp\nSTATE t\nDER dt\ndt = -t\nt: 3\nEND\n");
  ASSERT_TRUE(run("syst temp\ndisp t")) << err();
  EXPECT_EQ(out(), "t = 3\n");
}

TEST_F(SessionCommands, ATimeVariableNamesTheTimeColumn) {
  write("clock.t", "CONTINUOUS SYSTEM clock\nSTATE x\nDER dx\nTIME tau\ndx = tau\nEND\n");
  ASSERT_TRUE(run("syst clock\nstore x tau\nsimu 0 1 0.5\nplot x(tau)\nplot tau(t)\ndisp tau t")) << err();
  EXPECT_EQ(out(), "tau = 1\nt = 1\n");
}

TEST_F(SessionCommands, ANonFiniteValueSaysWhichOperationMadeIt) {
  write("logx.t", "CONTINUOUS SYSTEM logx\nSTATE x\nDER dx\ndx = 0*x\ny = 2*x\n"
                  "r = 1 + sqrt(y - 1)\nx: 0.25\nEND\n");
  ASSERT_TRUE(run("syst logx\nsimu 0 1\ndisp x r")) << err();
  EXPECT_EQ(out(),
            "x = 0.25\nr = nan\n"
            "logx.t:6:1: note: r[logx] = nan: sqrt(y - 1) = nan for y - 1 = -0.5 (with y = 0.5)\n"
            "  r = 1 + sqrt(y - 1)\n  ^\n");
  // A finite value needs no note.
  ASSERT_TRUE(run("disp x")) << err();
  EXPECT_EQ(out(), "x = 0.25\n");
}

}  // namespace
}  // namespace clyde::test
