// Block documentation generated from the declarations: the tables, their
// text and markdown, and the markers docs/blocks.md keeps them between.
#include <gtest/gtest.h>

#include "interpreter/system/block_doc.hpp"
#include "interpreter/system/doc_tables.hpp"

namespace clyde::test {
namespace {

using interp::BlockValues;

// Two joints' worth of numbered variables, and one of a kind.
class Pair final : public interp::Cloneable<Pair> {
 public:
  Pair() {
    for (int i = 1; i <= 2; ++i) {
      const std::string k = std::to_string(i);
      declare_input({.name = "u" + k, .unit = "N", .value = 0, .doc = "force on joint " + k});
      declare_state({.name = "x" + k, .unit = "m", .doc = "position of joint " + k, .derivative = "dx" + k});
      declare_parameter({.name = "m" + k, .unit = "kg", .value = 1.0 * i, .min = 0,
                         .doc = "mass " + k + " (eq. 2-14)"});
    }
    declare_parameter({.name = "n", .value = 3, .min = 1, .integer = true, .doc = "a | count"});
    y_ = declare_output({.name = "y", .unit = "m", .doc = "x1 + x2", .depends_on = interp::no_inputs()});
    declare_unit({y_});
    declare_unit({variables()[2].paired, variables()[6].paired});
  }
  void evaluate(int, BlockValues&) override {}
  int y_;
};

TEST(BlockDoc, NumberedVariablesShareARow) {
  const std::vector<interp::DocTable> t = interp::block_tables(Pair());
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].title, "parameters");
  ASSERT_EQ(t[0].rows.size(), 2u);
  EXPECT_EQ(t[0].rows[0].names, std::vector<std::string>({"m1", "m2"}));
  // Defaults that differ are listed; "2-14" is no joint number.
  EXPECT_EQ(t[0].rows[0].cells, std::vector<std::string>({"kg", "1 2", ">= 0", "mass i (eq. 2-14)"}));
  EXPECT_EQ(t[0].rows[1].cells, std::vector<std::string>({"-", "3", "an integer >= 1", "a | count"}));
  EXPECT_EQ(t[1].title, "inputs");
  EXPECT_EQ(t[2].title, "states");
  EXPECT_EQ(t[2].rows[0].cells, std::vector<std::string>({"m", "0", "dx1 dx2", "yes", "position of joint i"}));
  EXPECT_EQ(t[3].title, "outputs");
  EXPECT_EQ(t[3].rows[0].cells, std::vector<std::string>({"m", "no input", "x1 + x2"}));
}

TEST(BlockDoc, TextAndMarkdown) {
  const std::vector<interp::DocTable> t = interp::block_tables(Pair());
  EXPECT_EQ(interp::tables_as_text({t[1]}),
            "inputs:\n"
            "  name   unit  default  description\n"
            "  u1 u2  N     0        force on joint i\n");
  EXPECT_EQ(interp::tables_as_markdown({t[0]}),
            "**parameters**\n\n"
            "| name | unit | default | range | description |\n"
            "|---|---|---|---|---|\n"
            "| `m1` `m2` | kg | 1 2 | >= 0 | mass i (eq. 2-14) |\n"
            "| `n` | - | 3 | an integer >= 1 | a \\| count |\n");
}

TEST(BlockDoc, HelpNeedsAnInstance) {
  interp::BlockType pair{.name = "pair", .summary = "two joints",
                         .make = [](const std::vector<std::string>&, std::string&) {
                           return std::unique_ptr<interp::Block>(new Pair);
                         },
                         .arguments = ""};
  const std::string help = interp::block_help(pair);
  EXPECT_EQ(help.rfind("pair - two joints\n\nwith no arguments (syst pair):\n\nparameters:\n", 0), 0u) << help;
  interp::BlockType needy{.name = "needy", .summary = "needs a file",
                          .make = [](const std::vector<std::string>&, std::string& e) {
                            e = "needy takes one argument, the file";
                            return std::unique_ptr<interp::Block>();
                          },
                          .arguments = "FILE"};
  EXPECT_EQ(interp::block_help(needy),
            "needy - needs a file\narguments: FILE\nits variables depend on its arguments (needy "
            "takes one argument, the file)\n");
}

TEST(DocTables, MarkersFindAndReplaceABlocksTables) {
  const std::string md = "# x\n" + interp::begin_marker("a") + "\nold\n" + interp::end_marker("a") +
                         "\ntext\n" + interp::begin_marker("b") + interp::end_marker("b") + "\n";
  EXPECT_EQ(interp::blocks_with_tables(md), std::vector<std::string>({"a", "b"}));
  EXPECT_EQ(interp::tables_in(md, "a"), "\nold\n");
  EXPECT_EQ(interp::tables_in(md, "b"), "");
  EXPECT_EQ(interp::tables_in(md, "c"), std::nullopt);
  const std::string replaced = interp::with_tables(md, "a", "\nnew\n");
  EXPECT_EQ(interp::tables_in(replaced, "a"), "\nnew\n");
  EXPECT_EQ(interp::tables_in(replaced, "b"), "");
  EXPECT_EQ(interp::with_tables(md, "c", "x"), md);
}

}  // namespace
}  // namespace clyde::test
