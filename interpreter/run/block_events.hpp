// Native blocks' events within a run (Block::on_event, Block::sample): the
// rounds of on_event at one instant, repeated while a block changes
// something, and the sampling of one sampled block. The simulator decides
// when (the start of a fresh run, located roots, sample instants, WHEN
// resets); this file does what happens then.
#pragma once

#include <string>
#include <vector>

#include "interpreter/compile/model.hpp"
#include "interpreter/run/model_ode.hpp"
#include "interpreter/run/results.hpp"

namespace clyde::interp {

class BlockEvents {
 public:
  BlockEvents(const Model& m, RunState& st, ModelOde& ode) : m_(m), st_(st), ode_(ode) {}

  // Every block's on_event at (t, y) (of the blocks with events:
  // BlockInstance::has_events), in model order, asked again (after
  // evaluating the model anew) while any returns true, at most kMaxRounds
  // times. `root_directions`, when given, are the integrator's (+1/-1/0 per
  // root function): each block is told which of its switches crossed, in
  // the first round. States a block set are copied into y; each change of
  // a discrete variable is appended to `events` (up to max_events).
  // Returns "" or why the run cannot go on; `changed` says whether any
  // block changed anything.
  std::string settle(double t, std::vector<double>& y, bool start,
                     const std::vector<int>* root_directions, std::vector<EventRecord>& events,
                     size_t max_events, bool& changed);

  // Samples Model::sampled_blocks()[k] at t (the model evaluated first, so
  // it sees what was sampled before it) and sets its next instant. Returns
  // "" or why the run cannot go on.
  std::string sample(int k, double t, std::vector<double>& y);

  static constexpr int kMaxRounds = 32;

 private:
  // Loads (t, y) and runs the continuous tapes.
  void evaluate(double t, const std::vector<double>& y);
  std::string block_name(int b) const;

  const Model& m_;
  RunState& st_;
  ModelOde& ode_;
};

}  // namespace clyde::interp
