// docs/blocks.md holds each block's tables between markers,
//   <!-- tables of block arm: generated, do not edit -->
//   ...
//   <!-- end of tables of block arm -->
// so that a test can compare them with the declarations and a tool can
// rewrite them (docs/blocks.md says how).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clyde::interp {

std::string begin_marker(std::string_view block);
std::string end_marker(std::string_view block);

// The blocks whose tables `markdown` holds, in order.
std::vector<std::string> blocks_with_tables(std::string_view markdown);

// The text between `block`'s markers (without them), or nothing when the
// markers are missing.
std::optional<std::string> tables_in(std::string_view markdown, std::string_view block);

// `markdown` with the text between `block`'s markers replaced by `tables`;
// unchanged when the markers are missing.
std::string with_tables(std::string_view markdown, std::string_view block, std::string_view tables);

// The markdown of the tables of the registered block `block` as the markers
// enclose them (with the blank lines around), or "" when there is no such
// block or it cannot be made without arguments.
std::string generated_tables(std::string_view block);

}  // namespace clyde::interp
