#include "interpreter/session/command_table.hpp"

#include "interpreter/session/command_runner.hpp"

namespace clyde::interp {

const std::vector<CommandInfo>& command_table() {
  static const std::vector<CommandInfo> table = {
      {"syst", "syst FILE ...", "load the systems of the named files together (replacing those loaded)",
       &CommandRunner::syst},
      {"par", "par [NAME[: VALUE] ...]", "set or show parameters", &CommandRunner::par},
      {"init", "init [NAME[: VALUE] ...]", "set or show initial values of states",
       &CommandRunner::init},
      {"store", "store [VAR ...]", "choose the variables recorded during simu", &CommandRunner::store},
      {"simu", "simu [T0 T1 [DT] | cont T2 [DT]]",
       "simulate from T0 to T1 storing every DT; alone, repeat; cont, go on from the last state",
       &CommandRunner::simu},
      {"sweep", "sweep NAME FROM TO COUNT ... | file FILE.csv -> OUTPUT ... [simu T0 T1 [DT]] [jobs N]",
       "run the model over a grid or list of parameter and initial values, on every core",
       &CommandRunner::sweep},
      {"algor", "algor [METHOD [H]]",
       "choose the integration method: dopri45 rkf45 adams bdf (variable step, H = largest step) "
       "or rk4 euler (fixed step H)",
       &CommandRunner::algor},
      {"error", "error [REL [ABS]]", "set or show the error tolerances of variable-step methods",
       &CommandRunner::error},
      {"disp", "disp [VAR ... | solver | events | runs | linear]",
       "show current values, the last run's solver statistics or events, the kept runs, or the linear model",
       &CommandRunner::disp},
      {"plot", "plot VAR ... | plot Y(X)", "plot stored variables of the last run against time (or Y against X) in the current panel",
       &CommandRunner::plot},
      {"show", "show VAR ...", "add stored variables of the last run to the current panel, keeping its axes",
       &CommandRunner::show},
      {"ashow", "ashow VAR ...", "add stored variables to the current panel, scaling its axes anew",
       &CommandRunner::ashow},
      {"axes", "axes [h|v [LO HI] ['LABEL'] ...]",
       "fix the current panel's axes (h, v) and label them (alone: automatic ranges again)",
       &CommandRunner::axes},
      {"split", "split ROWS COLS [PANEL]", "lay out panels on a grid and select one (row by row)",
       &CommandRunner::split},
      {"text", "text ['TITLE']", "title the current panel", &CommandRunner::text},
      {"legend", "legend [CORNER|outside|below|off]",
       "place the current panel's legend (CORNER: top left, bottom right, ...; alone: auto)",
       &CommandRunner::legend},
      {"mark", "mark [h|v AT ['TEXT']]", "draw a line across the current panel at AT (alone: none)",
       &CommandRunner::mark},
      {"hcopy", "hcopy FILE", "write the plot to FILE (.svg, .png or .pdf)", &CommandRunner::hcopy},
      {"export", "export FILE [VAR ...]",
       "write the last run's stored variables to FILE (.csv, or SIMNON's .d layout)",
       &CommandRunner::export_results},
      {"freq", "freq VAR [T0 [T1]]",
       "the dominant oscillation frequency of a stored variable (from T0 to T1), by mean "
       "crossings and by spectral peak",
       &CommandRunner::freq},
      {"linearize", "linearize [INPUTS -> OUTPUTS]",
       "linearise the model about its initial values and parameters: A, B, C, D between inputs "
       "(parameters or unconnected inputs) and outputs",
       &CommandRunner::linearize},
      {"poles", "poles [N]", "the poles of the linear model (the N smallest), one a line",
       &CommandRunner::poles},
      {"zeros", "zeros [N]", "the transmission zeros of the linear model's square channel",
       &CommandRunner::zeros},
      {"pzmap", "pzmap [N]", "the poles and zeros as a run that plot draws as points (x: re)",
       &CommandRunner::pzmap},
      {"bode", "bode W0 W1 [N]",
       "the frequency response at N frequencies (300) from W0 to W1 rad/s, kept as a run",
       &CommandRunner::bode},
      {"step", "step T1 [DT] [modes N]", "the unit step response from 0 to T1 (every DT), kept as a run",
       &CommandRunner::step},
      {"impulse", "impulse T1 [DT] [modes N]", "the unit impulse response from 0 to T1 (every DT), kept as a run",
       &CommandRunner::impulse},
      {"ident", "ident [ls dcmotor U -> Y [speed W] [filter BW] [hold H [H]] [fix P[: V] ...] [from RUN] | "
                "oe P ... -> Y [= COLUMN] ... [from RUN] [start ls] [jacobian sens|diff]]",
       "identify a0 a1 a2 f1 f2 of a DC motor with friction from stored signals by least squares "
       "through state-variable filters, or any parameters by output error (alone: the last estimates)",
       &CommandRunner::ident},
      {"list", "list [sorted | FILE]", "show the sorted statements of the model, or a system file",
       &CommandRunner::list},
      {"save", "save FILE", "write the parameters and initial values to FILE (.par added) as PAR and INIT commands",
       &CommandRunner::save},
      {"get", "get FILE", "read parameters and initial values written by save", &CommandRunner::get},
      {"import", "import FILE.csv", "add measured data as a system whose outputs are its columns, interpolated in time",
       &CommandRunner::import},
      {"let", "let NAME = EXPRESSION", "set a macro variable (used in numbers as NAME, in words as $NAME)",
       &CommandRunner::let},
      {"write", "write ITEM ...", "print text, numbers and the values of variables",
       &CommandRunner::write},
      {"for", "for NAME = FIRST to LAST [step STEP] ... next [NAME]",
       "repeat the commands up to NEXT (in macros and command files)", nullptr},
      {"next", "next [NAME]", "end a FOR loop", nullptr},
      {"if", "if CONDITION goto LABEL", "jump when the condition holds (non-zero)", nullptr},
      {"goto", "goto LABEL", "jump to LABEL (in macros and command files)", nullptr},
      {"label", "label NAME", "a place GOTO can jump to", nullptr},
      {"dyngen", "dyngen FILE [ne|le] [text|latex|system FILE.t|motion FILE.t|cpp FILE.cpp]",
       "derive an arm's M(q) and Q(q, q') symbolically (Newton-Euler or Lagrange-Euler) from a "
       "table whose entries may be names, or (dyngen ritz N) the Ritz-Kantorovitch flexible "
       "link; print them or write a system",
       &CommandRunner::dyngen},
      {"help", "help [COMMAND]", "describe the commands", &CommandRunner::help},
      {"stop", "stop", "leave Clyde", &CommandRunner::stop},
  };
  return table;
}

const CommandInfo* find_command(std::string_view lower_name) {
  for (const CommandInfo& c : command_table())
    if (c.name == lower_name) return &c;
  return nullptr;
}

}  // namespace clyde::interp
