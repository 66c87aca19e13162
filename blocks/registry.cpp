#include "blocks/registry.hpp"

#include "blocks/arm_block.hpp"
#include "blocks/arm/symbolic/dyngen_tool.hpp"
#include "blocks/beam/beam_exact_block.hpp"
#include "blocks/beam/beam_modal_block.hpp"
#include "blocks/beam/beam_ritz.hpp"
#include "blocks/beam/beam_springs.hpp"
#include "blocks/control/dsc1.hpp"
#include "blocks/control/pid_block.hpp"
#include "blocks/import_block.hpp"
#include "blocks/linear/state_space.hpp"
#include "blocks/linear/transfer_function.hpp"
#include "blocks/motor/dc_motor.hpp"
#include "blocks/mq3_block.hpp"
#include "blocks/sources/noise.hpp"
#include "blocks/sources/prbs.hpp"
#include "blocks/sources/pulse.hpp"
#include "blocks/sources/ramp.hpp"
#include "blocks/sources/sine.hpp"
#include "blocks/sources/square.hpp"
#include "blocks/sources/step.hpp"
#include "blocks/sources/table.hpp"
#include "blocks/spring_beam.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks {

void register_all() {
  interp::register_tool(arm::symbolic::dyngen_tool());
  interp::register_block(
      {.name = "arm",
       .summary = "a serial arm from a Denavit-Hartenberg table (default: the thesis arm)",
       .make = &ArmBlock::make,
       .arguments = "[FILE] [mq]: an arm table file (default: the thesis's three-link arm); mq adds "
                    "M_i_j and Q_i of eq. 2-14 as auxiliaries"});
  interp::register_block({.name = "mq3",
                          .summary = "the thesis's MQValue (M^-1 and Q of the three-link arm)",
                          .make = &make_mq3});
  interp::register_block(
      {.name = "springbeam",
       .summary = "a flexible link as n rigid parts joined by springs (thesis ch. 5)",
       .make = &SpringBeamBlock::make,
       .arguments = "[n] [a]: n parts, an integer >= 1 and <= 4096 (default 2); a (or 4-38a) for "
                    "k = n E I/L (eq. 4-38a) instead of k = (n+1) E I/L (eq. 4-38)"});
  interp::register_block(beam_ritz_type());
  interp::register_block(beam_springs_type());
  interp::register_block(
      {.name = "beam_exact",
       .summary = "the one-link flexible arm by its exact transfer functions (thesis 4.2)",
       .make = &beam::BeamExactBlock::make,
       .arguments = "[N]: the flexible modes of its modal expansion, used to simulate (an integer "
                    ">= 1 and <= 200, default 8); linear analysis uses G itself"});
  interp::register_block(
      {.name = "beam_modal",
       .summary = "the one-link flexible arm with N cantilever modes (thesis 4.3)",
       .make = &beam::BeamModalBlock::make,
       .arguments = "[N]: the cantilever modes (an integer >= 1 and <= 200, default 8)"});
  interp::register_block(
      {.name = "tf",
       .summary = "a linear block from its transfer function's coefficients (input u, output y)",
       .make = &make_tf,
       .arguments = "NUM, DEN: the numerator's and denominator's coefficients, highest power "
                    "first, separated by blanks; proper (tf(1, 1 2 5) is 1/(s^2 + 2 s + 5))"});
  interp::register_block(
      {.name = "ss",
       .summary = "a linear block from its state-space matrices A, B, C, D",
       .make = &make_ss,
       .arguments = "A, B, C[, D]: rows separated by ';', numbers by blanks (D zero when left "
                    "out), or FILE: a file of the matrices, each after its name"});
  interp::register_block(
      {.name = "import",
       .summary = "measured data from a CSV file: one output a column, interpolated in time",
       .make =
           [](const std::vector<std::string>& args, std::string& error) {
             if (args.size() != 1) {
               error = "import takes one argument, the CSV file";
               return std::unique_ptr<interp::Block>();
             }
             return import_csv(args[0], error);
           },
       .arguments = "FILE: a CSV file, a header row of names with time first"});
  interp::register_block(
      {.name = "dcmotor",
       .summary = "a DC motor with viscous and Coulomb friction that really sticks (thesis eq. 6-1)",
       .make = &DcMotorBlock::make});
  for (interp::BlockType source : {sources::step_type(), sources::ramp_type(), sources::sine_type(),
                                   sources::square_type(), sources::pulse_type(), sources::prbs_type(),
                                   sources::noise_type(), sources::table_type()})
    interp::register_block(std::move(source));
  interp::register_block(control::pid_type());
  interp::register_block(control::dsc1_type());
}

}  // namespace clyde::blocks
