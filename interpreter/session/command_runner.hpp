// Executes one command against a session through the session's public
// interface; throws UserError on bad input, placed at the argument it is
// about. One object a command; the handlers are split by family into
// commands/*.cpp.
#pragma once

#include <filesystem>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/compile/model.hpp"
#include "interpreter/session/session.hpp"
#include "lang/argument_forms.hpp"

namespace clyde::interp {

struct Curve;

class CommandRunner {
 public:
  CommandRunner(Session& s, const ast::Command& cmd, const SourcePtr& src)
      : s_(s), cmd_(cmd), src_(src) {}

  void execute();

  // commands/system_commands.cpp
  void syst();
  void import();
  void list();
  // commands/setting_commands.cpp
  void par();
  void init();
  void store();
  void algor();
  void error();
  // commands/parameter_files.cpp
  void save();
  void get();
  // commands/run_commands.cpp
  void simu();
  // commands/sweep_commands.cpp
  void sweep();
  // commands/result_commands.cpp
  void disp();
  void export_results();
  void freq();
  // commands/analysis_commands.cpp
  void linearize();
  void poles();
  void zeros();
  void pzmap();
  void bode();
  void step();
  void impulse();
  // commands/ident_commands.cpp
  void ident();
  // commands/ident_oe_commands.cpp: `ident oe ...`, and `ident` after one
  void ident_oe();
  // The data an identification fits: the latest simulation, or the kept run
  // that argument run_arg numbers; fails when there is none. Held by
  // pointer: keeping the fit's run may drop the oldest.
  std::shared_ptr<const Results> data_run(std::optional<size_t> run_arg);
  // commands/plot_commands.cpp
  void plot();
  void show();
  void ashow();
  void axes();
  void split();
  void text();
  void legend();
  void mark();
  void hcopy();
  // commands/macro_commands.cpp
  void let();
  void write();
  // commands/dyngen_commands.cpp
  void dyngen();
  // commands/help_commands.cpp
  void help();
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
  // As variable(i), but `t` with no variable of that name is the time: kTime.
  static constexpr int kTime = -2;
  int variable_or_time(size_t i);
  int variable(const ast::Ref& ref, uint32_t offset);
  int variable(std::string_view name, std::string_view system, uint32_t offset, uint32_t length);

  // Parses argument i, whose text (after macro substitution) is `text`,
  // with one of lang's argument parsers (lang/argument_forms.hpp). Text as
  // written is parsed in place, so errors point into the command; a
  // substituted text is parsed on its own and its error placed at the
  // argument (positions in the result then refer to that text).
  template <class Parse>
  auto parse_arg(size_t i, const std::string& text, Parse parse)
      -> decltype(parse(SourcePtr(), 0u, 0u, std::declval<Diagnostics&>())) {
    const ast::CommandArg& a = cmd_.args[i];
    Diagnostics diags;
    if (a.kind == ast::CommandArg::Kind::Word && text == a.text) {
      auto parsed = parse(src_, a.offset, a.end, diags);
      if (!parsed) throw UserError{diags};
      return parsed;
    }
    auto own = std::make_shared<const Source>("<argument>", text);
    auto parsed = parse(own, 0, static_cast<uint32_t>(text.size()), diags);
    if (!parsed)
      fail_arg(i, (diags.all().empty() ? std::string("malformed") : diags.all().front().message) +
                      " (in '" + text + "')");
    return parsed;
  }

  void set_values(bool parameters);
  void show_value(int var);
  // A file on the search path, or a failure naming what was looked for
  // (`kind`: "system file", "data file", "file").
  std::filesystem::path find_file(const std::string& name, std::string_view kind, uint32_t offset);
  CheckedSystemPtr block(size_t arg, const ast::BlockSpec& spec);
  CheckedSystemPtr imported(size_t arg, const ast::BlockSpec& spec);
  void add_made(std::vector<CheckedSystemPtr>& systems, CheckedSystemPtr made, size_t i);
  std::vector<int> store_list();
  // Linear analysis (commands/analysis_commands.cpp): the linearisation for
  // the present model and settings, made on demand (and reported) when
  // there is none; the default channel, described; `disp linear`.
  std::shared_ptr<const LinearAnalysis> current_linear();
  std::shared_ptr<const LinearAnalysis> make_linear(std::vector<int> inputs, std::vector<int> outputs,
                                                    std::string chosen);
  std::string default_channel(std::vector<int>& inputs, std::vector<int>& outputs);
  void report_linear(const LinearAnalysis& a, const std::string& prefix);
  void disp_linear();
  const AnalyticResponse* analytic(const LinearAnalysis& a);
  void need_channel(const LinearAnalysis& a);
  // The first `count` poles or zeros (-1: all, or 10 of a closed form).
  std::vector<std::complex<double>> pole_values(const LinearAnalysis& a, int count);
  std::vector<std::complex<double>> zero_values(const LinearAnalysis& a, int count);
  int count_arg(size_t i);
  void keep_response(Results r, const std::string& what);
  void time_response(bool impulse);
  std::vector<Curve> curves();
  void draw();

  Session& s_;
  const ast::Command& cmd_;
  const SourcePtr& src_;
};

// Values shown to the user: ten significant digits, as SIMNON showed them.
constexpr int kShownDigits = 10;

}  // namespace clyde::interp
