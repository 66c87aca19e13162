// A block's documentation generated from its declarations: the tables of
// its parameters, inputs, states, outputs and auxiliaries, as plain text for
// `help BLOCK` and as markdown for docs/blocks.md, so that neither can drift
// from the code.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::interp {

// One table: a title ("parameters"), a header and rows of cells. The first
// cell of a row holds its names: joint variables that differ only in their
// number (tau1 tau2 tau3) share one row, their description saying "i".
struct DocTable {
  std::string title;
  std::vector<std::string> header;
  struct Row {
    std::vector<std::string> names;
    std::vector<std::string> cells;  // after the names
  };
  std::vector<Row> rows;
};

std::vector<DocTable> block_tables(const Block& block);

// Aligned columns under each table's title.
std::string tables_as_text(const std::vector<DocTable>& tables);
// One markdown table per DocTable, each after a "**title**" line, names in
// backticks.
std::string tables_as_markdown(const std::vector<DocTable>& tables);

// The instance `help BLOCK` and docs/blocks.md describe: the block made with
// no arguments, or null (and `error` says why) when it needs some.
std::unique_ptr<Block> default_instance(const BlockType& type, std::string& error);

// `help BLOCK`: the summary, the arguments, and the tables of the default
// instance.
std::string block_help(const BlockType& type);

// The registered blocks with their summaries, a line each, for `help`.
std::string block_list();

}  // namespace clyde::interp
