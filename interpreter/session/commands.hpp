// The command table: every command's name, usage, one-line summary and
// handler in one place, so that `help`, completion and the command reference
// cannot drift apart.
#pragma once

#include <string_view>
#include <vector>

#include "interpreter/session/session.hpp"

namespace clyde::interp {

class CommandRunner;

struct CommandInfo {
  std::string_view name;
  std::string_view usage;
  std::string_view summary;
  void (CommandRunner::*handler)();  // null: control flow, run by the session
};

const std::vector<CommandInfo>& command_table();
const CommandInfo* find_command(std::string_view lower_name);

// Executes one command against a session; throws UserError on bad input.
class CommandRunner {
 public:
  CommandRunner(Session& s, const ast::Command& cmd, const SourcePtr& src)
      : s_(s), cmd_(cmd), src_(src) {}

  void execute();

  void syst();
  void par();
  void init();
  void store();
  void simu();
  void algor();
  void error();
  void disp();
  void export_results();
  void freq();
  void plot();
  void show();
  void ashow();
  void axes();
  void split();
  void text();
  void hcopy();
  void list();
  void help();
  void save();
  void get();
  void import();
  void let();
  void write();
  void stop();

 private:
  [[noreturn]] void fail(uint32_t offset, const std::string& message, uint32_t length = 1);
  [[noreturn]] void fail_arg(size_t i, const std::string& message);
  void need_args(size_t min, size_t max);
  const Model& model();  // fails when no systems are loaded

  // Argument access, with macro arguments substituted.
  std::string word(size_t i);
  std::string expand(size_t i, const std::string& text);
  double number(size_t i);
  double value_of(const ast::Expr& e);
  // A variable named by argument i (`x`, `x[sys]`), or by an assignment's target.
  int variable(size_t i);
  int variable(const ast::Ref& ref, uint32_t offset);
  int variable(std::string_view name, std::string_view system, uint32_t offset, uint32_t length);

  void set_values(bool parameters);
  void show_value(int var);
  std::filesystem::path find_system_file(const std::string& name, uint32_t offset);
  CheckedSystemPtr block(size_t arg, const std::string& spec);
  CheckedSystemPtr imported(size_t arg, const std::string& spec);
  static bool is_csv(const std::string& spec);
  void load(std::vector<CheckedSystemPtr> systems, bool keep);
  std::vector<int> store_list();
  std::vector<Curve> curves();
  Gnuplot& gnuplot();
  void draw();

  Session& s_;
  const ast::Command& cmd_;
  const SourcePtr& src_;
};

// Where a name is found: the current directory, the directory of the running
// macro, then each directory of CLYDE_PATH. Tries NAME, NAME.t, and a
// case-insensitive match of either (names are case-insensitive).
std::optional<std::filesystem::path> find_on_path(const std::string& name,
                                                  const std::vector<std::filesystem::path>& dirs);

}  // namespace clyde::interp
