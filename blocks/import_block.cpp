#include "blocks/import_block.hpp"

#include <optional>
#include <vector>

#include "blocks/sources/csv_columns.hpp"
#include "blocks/sources/sample_hold.hpp"

namespace clyde::blocks {
namespace {

class ImportBlock final : public interp::Cloneable<ImportBlock> {
 public:
  ImportBlock(std::vector<std::string> names, std::vector<double> time,
              std::vector<std::vector<double>> columns)
      : time_(std::move(time)), columns_(std::move(columns)) {
    time_var_ = declare_time();
    // The columns are functions of time alone.
    for (const std::string& n : names)
      outputs_.push_back(declare_output({.name = n, .doc = "imported column",
                                         .depends_on = interp::no_inputs()}));
    declare_unit(outputs_);
  }

  // Linear interpolation; before the first and after the last sample the end
  // values hold.
  void evaluate(int, interp::BlockValues& v) override {
    const double t = v.get(time_var_);
    for (size_t c = 0; c < outputs_.size(); ++c) v.set(outputs_[c], linear_hold(time_, columns_[c], t));
  }

 private:
  int time_var_;
  std::vector<int> outputs_;
  std::vector<double> time_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace

std::unique_ptr<interp::Block> import_csv(const std::string& path, std::string& error) {
  std::optional<CsvColumns> csv = read_csv_columns(path, error);
  if (!csv) return nullptr;
  return std::make_unique<ImportBlock>(std::move(csv->names), std::move(csv->time), std::move(csv->columns));
}

}  // namespace clyde::blocks
