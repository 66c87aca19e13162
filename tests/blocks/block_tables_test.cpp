// Every registered block is declared consistently, and docs/blocks.md shows
// the tables its declarations generate: the test fails when the doc and the
// code disagree (build/update_block_tables docs/blocks.md rewrites them).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "blocks/registry.hpp"
#include "interpreter/system/block_doc.hpp"
#include "interpreter/system/doc_tables.hpp"

namespace clyde::test {
namespace {

std::string blocks_md() {
  std::ifstream in(std::string(CLYDE_SOURCE_DIR) + "/docs/blocks.md", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class BlockTables : public ::testing::Test {
 protected:
  void SetUp() override { blocks::register_all(); }
};

TEST_F(BlockTables, EveryBlockIsDeclaredConsistently) {
  for (const std::string& name : interp::block_type_names()) {
    std::string error;
    const std::unique_ptr<interp::Block> b = interp::default_instance(*interp::find_block_type(name), error);
    if (!b) continue;  // import: its variables come from its file
    for (const std::string& p : interp::declaration_problems(*b)) ADD_FAILURE() << name << ": " << p;
  }
}

TEST_F(BlockTables, DocsShowTheDeclaredTables) {
  const std::string md = blocks_md();
  ASSERT_FALSE(md.empty()) << "cannot read docs/blocks.md";
  const std::vector<std::string> documented = interp::blocks_with_tables(md);
  for (const std::string& name : interp::block_type_names()) {
    const std::string generated = interp::generated_tables(name);
    if (generated.empty()) continue;
    const std::optional<std::string> shown = interp::tables_in(md, name);
    if (!shown) {
      ADD_FAILURE() << "docs/blocks.md has no tables for the block " << name << " (add the lines\n"
                    << interp::begin_marker(name) << "\n" << interp::end_marker(name)
                    << "\nand run build/update_block_tables docs/blocks.md)";
      continue;
    }
    EXPECT_EQ(*shown, generated) << "docs/blocks.md's tables of " << name
                                 << " differ from its declarations; run build/update_block_tables docs/blocks.md";
  }
  for (const std::string& name : documented)
    EXPECT_NE(interp::generated_tables(name), "") << "docs/blocks.md has tables for " << name
                                                  << ", which is no block that can be made without arguments";
}

}  // namespace
}  // namespace clyde::test
