// `syst` of a file that is not quite a system file: a misspelt keyword or an
// empty file is reported at the file's own line and column; only a file that
// starts like nothing of a system (a command file) is refused at the command.
#include "tests/interpreter/support/session_fixture.hpp"

namespace clyde::test {
namespace {

class SystFileErrors : public SessionTest {};

TEST_F(SystFileErrors, AMisspeltKeywordIsReportedInTheFile) {
  write("kw.t", "CONTINOUS SYSTEM kw\nSTATES x\nDER dx\ndx = -x\nEND\n");
  EXPECT_FALSE(run("syst kw"));
  EXPECT_EQ(err(),
            "kw.t:1:1: error: unknown system kind 'CONTINOUS' (did you mean CONTINUOUS?)\n"
            "  CONTINOUS SYSTEM kw\n  ^~~~~~~~~\n"
            "kw.t:2:1: error: unknown declaration 'STATES' (did you mean STATE?)\n"
            "  STATES x\n  ^~~~~~\n");
  EXPECT_EQ(out(), "");
  EXPECT_EQ(session().systems().size(), 0u);
}

TEST_F(SystFileErrors, AnEmptyFileIsReportedAtItsStart) {
  write("empty.t", "");
  write("note.t", "\" to be written\n");
  EXPECT_FALSE(run("syst empty"));
  EXPECT_EQ(err(), "empty.t:1:1: error: 'empty.t' is empty\n  \n  ^\n");
  EXPECT_FALSE(run("syst note"));
  EXPECT_EQ(err(), "note.t:1:1: error: 'note.t' holds only comments\n  \" to be written\n  ^\n");
}

TEST_F(SystFileErrors, ACommandFileIsRefusedAtTheCommand) {
  write("cmds.t", "syst decay\nsimu 0 1\n");
  EXPECT_FALSE(run("syst cmds"));
  EXPECT_EQ(err(),
            "cmd:1:6: error: 'cmds.t' holds no system (a system file starts with CONTINUOUS, "
            "DISCRETE or CONNECTING SYSTEM)\n  syst cmds\n       ^~~~\n");
}

}  // namespace
}  // namespace clyde::test
