#include "tests/fuzz/parse_harness.hpp"

#include <memory>
#include <sstream>
#include <string>

#include "interpreter/check/checked_system.hpp"
#include "interpreter/compile/model.hpp"
#include "lang/argument_forms.hpp"
#include "lang/parse.hpp"

namespace clyde::fuzz {

void run_parse_input(const uint8_t* data, size_t size) {
  auto src = std::make_shared<const Source>("fuzz.t", std::string(reinterpret_cast<const char*>(data), size));
  {
    Diagnostics diags;
    auto file = std::make_shared<ast::SystemFile>(parse_system_file(src, diags));
    auto systems = interp::check_systems(file, diags);
    if (!diags.has_errors() && !systems.empty()) {
      auto model = interp::Model::assemble(systems, diags);
      if (model) (void)model->sorted_listing();
    }
    std::ostringstream out;
    print(out, diags);
  }
  {
    Diagnostics diags;
    ast::CommandFile commands = parse_command_file(src, diags);
    std::ostringstream out;
    print(out, diags);
  }
  {
    // The argument forms, on the whole text and on its second half.
    Diagnostics diags;
    const auto n = static_cast<uint32_t>(size);
    for (uint32_t begin : {uint32_t{0}, n / 2}) {
      (void)parse_reference(src, begin, n, diags);
      (void)parse_plot_item(src, begin, n, diags);
      (void)parse_block_spec(src, begin, n, diags);
      (void)parse_word_template(src, begin, n, diags);
    }
    std::ostringstream out;
    print(out, diags);
  }
}

}  // namespace clyde::fuzz
