#include "blocks/registry.hpp"

#include "blocks/arm_block.hpp"
#include "blocks/import_block.hpp"
#include "blocks/mq3_block.hpp"
#include "blocks/spring_beam.hpp"
#include "interpreter/system/block.hpp"

namespace clyde::blocks {

void register_all() {
  interp::register_block({"arm", "a serial arm from a Denavit-Hartenberg table (default: the thesis arm)",
                          &ArmBlock::make});
  interp::register_block({"mq3", "the thesis's MQValue (M^-1 and Q of the three-link arm)", &make_mq3});
  interp::register_block({"springbeam",
                          "a flexible link as n rigid parts joined by springs (thesis ch. 5)",
                          &SpringBeamBlock::make});
  interp::register_block({"import", "measured data from a CSV file: one output a column, interpolated in time",
                          [](const std::vector<std::string>& args, std::string& error) {
                            if (args.size() != 1) {
                              error = "import takes one argument, the CSV file";
                              return std::unique_ptr<interp::Block>();
                            }
                            return interp::import_csv(args[0], error);
                          }});
}

}  // namespace clyde::blocks
