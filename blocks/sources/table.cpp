#include "blocks/sources/table.hpp"

#include <limits>
#include <optional>
#include <utility>

#include "blocks/sources/csv_columns.hpp"
#include "blocks/sources/sample_hold.hpp"

namespace clyde::blocks::sources {
namespace {

enum class Hold { Zero, Linear };

class TableBlock final : public interp::Cloneable<TableBlock> {
 public:
  TableBlock(Hold hold, std::string column, std::vector<double> time, std::vector<double> value)
      : hold_(hold), time_(std::move(time)), value_(std::move(value)) {
    gain_ = declare_parameter({.name = "gain", .value = 1, .doc = "the factor on the column's values"});
    offset_ = declare_parameter({.name = "offset", .value = 0, .doc = "added after the gain"});
    delay_ = declare_parameter({.name = "delay", .unit = "s", .value = 0,
                                .doc = "the shift of the file's time: row time + delay is when it applies"});
    const std::string what = "column " + column + (hold == Hold::Zero ? ", held from row to row" : ", linear between rows");
    if (hold_ == Hold::Zero) {
      y_ = declare_discrete({.name = "y", .doc = "gain f(t - delay) + offset, f the " + what});
    } else {
      t_ = declare_time();
      y_ = declare_output({.name = "y", .doc = "gain f(t - delay) + offset, f the " + what,
                           .depends_on = interp::no_inputs()});
      declare_unit({y_});
    }
  }

  void evaluate(int, interp::BlockValues& v) override {
    if (hold_ == Hold::Linear) v.set(y_, level(v, linear_hold(time_, value_, v.get(t_) - v.get(delay_))));
  }

  bool sampled() const override { return true; }

  double sample(double t, interp::BlockValues& v) override {
    // The rows apply from time_[i] + delay on: that sum, not t - delay, decides
    // which row holds, so a sample at a returned breakpoint takes its row.
    const double d = v.get(delay_);
    size_t n = samples_up_to(time_, t - d);
    while (n > 0 && time_[n - 1] + d > t) --n;
    while (n < time_.size() && time_[n] + d <= t) ++n;
    if (hold_ == Hold::Zero) v.set(y_, level(v, value_[n == 0 ? 0 : n - 1]));
    return n < time_.size() ? time_[n] + d : std::numeric_limits<double>::infinity();
  }

 private:
  double level(interp::BlockValues& v, double f) const { return v.get(gain_) * f + v.get(offset_); }

  Hold hold_;
  std::vector<double> time_, value_;
  int gain_, offset_, delay_, t_ = -1, y_;
};

}  // namespace

std::unique_ptr<interp::Block> make_table(const std::vector<std::string>& args, std::string& error) {
  if (args.empty() || args.size() > 3) {
    error = "table takes a CSV file, then optionally a column and zoh or linear: table(data.csv,u,linear)";
    return nullptr;
  }
  Hold hold = Hold::Zero;
  std::optional<std::string> column;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "zoh" || args[i] == "linear") {
      hold = args[i] == "zoh" ? Hold::Zero : Hold::Linear;
      if (i + 1 < args.size()) {
        error = "table: the hold (" + args[i] + ") comes last, after the column";
        return nullptr;
      }
    } else {
      column = args[i];
    }
  }
  std::optional<CsvColumns> csv = read_csv_columns(args[0], error);
  if (!csv) return nullptr;
  size_t c = 0;
  if (column) {
    while (c < csv->names.size() && csv->names[c] != *column) ++c;
    if (c == csv->names.size()) {
      error = args[0] + " has no column '" + *column + "' (its columns:";
      for (const std::string& n : csv->names) error += " " + n;
      error += ")";
      return nullptr;
    }
  } else if (csv->names.size() > 1) {
    error = args[0] + " has " + std::to_string(csv->names.size()) + " columns after time; name one (table(" +
            args[0] + "," + csv->names[0] + "))";
    return nullptr;
  }
  return std::make_unique<TableBlock>(hold, csv->names[c], std::move(csv->time), std::move(csv->columns[c]));
}

interp::BlockType table_type() {
  return {.name = "table",
          .summary = "one column of a CSV file as a source, held from row to row or linear between rows",
          .make = &make_table,
          .arguments = "FILE[,COLUMN][,zoh|linear]: a CSV file as import reads it; COLUMN when it has "
                       "several after time; zoh (the default) holds each row to the next, linear "
                       "interpolates"};
}

}  // namespace clyde::blocks::sources
