// update_block_tables FILE.md: rewrites the generated tables of every block
// FILE marks (docs/blocks.md) from the blocks' declarations, so that the doc
// follows the code; tests/blocks/block_tables_test.cpp fails until it has.
#include <fstream>
#include <iostream>
#include <sstream>

#include "blocks/registry.hpp"
#include "interpreter/system/doc_tables.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: update_block_tables FILE.md\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "update_block_tables: cannot read " << argv[1] << "\n";
    return 1;
  }
  std::ostringstream s;
  s << in.rdbuf();
  clyde::blocks::register_all();
  std::string md = s.str();
  for (const std::string& block : clyde::interp::blocks_with_tables(md)) {
    const std::string tables = clyde::interp::generated_tables(block);
    if (tables.empty()) {
      std::cerr << "update_block_tables: no block " << block << " that can be made without arguments\n";
      return 1;
    }
    md = clyde::interp::with_tables(md, block, tables);
  }
  if (md == s.str()) return 0;
  std::ofstream out(argv[1], std::ios::binary);
  out << md;
  return out ? 0 : 1;
}
