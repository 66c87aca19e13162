#include "interpreter/run/block_events.hpp"

#include "interpreter/system/block.hpp"
#include "interpreter/text/number_format.hpp"

#include <cmath>

namespace clyde::interp {
namespace {

std::string number(double x) { return format_number(x, kMessageDigits); }

}  // namespace

void BlockEvents::evaluate(double t, const std::vector<double>& y) {
  ode_.load(t, y.data());
  run(m_.rhs(), st_.slots.data(), st_.modes.data());
  run(m_.rest(), st_.slots.data(), st_.modes.data());
}

std::string BlockEvents::block_name(int b) const {
  return "block " + m_.systems()[m_.blocks()[b].system]->name;
}

std::string BlockEvents::settle(double t, std::vector<double>& y, bool start,
                                const std::vector<int>* root_directions,
                                std::vector<EventRecord>& events, size_t max_events,
                                bool& changed) {
  changed = false;
  if (!m_.any_block_events()) return "";
  const auto& discretes = m_.block_discretes();
  std::vector<double> before(discretes.size());
  std::vector<int> restless;  // blocks that changed something in the last round
  for (int round = 0; round < kMaxRounds; ++round) {
    evaluate(t, y);
    for (size_t i = 0; i < discretes.size(); ++i) before[i] = st_.slots[discretes[i].slot];
    restless.clear();
    for (size_t b = 0; b < m_.blocks().size(); ++b) {
      const BlockInstance& bi = m_.blocks()[b];
      if (!bi.has_events) continue;
      BlockEvent event{.t = t, .start = start};
      if (round == 0 && root_directions) {
        const auto& sw = m_.switches();
        for (size_t k = 0; k < sw.size(); ++k) {
          const int dir = (*root_directions)[static_cast<size_t>(m_.mode_root_count()) + k];
          if (sw[k].block == static_cast<int>(b) && dir != 0) event.crossed.emplace_back(sw[k].var, dir);
        }
      }
      BlockValues values(st_.slots.data(), bi.slots.data());
      if (bi.block->on_event(event, values)) restless.push_back(static_cast<int>(b));
    }
    if (restless.empty()) return "";
    changed = true;
    // A block may have set its own states (a motor that sticks: speed 0).
    const auto& states = m_.state_slots();
    for (size_t i = 0; i < states.size(); ++i) y[i] = st_.slots[states[i]];
    for (size_t i = 0; i < discretes.size(); ++i) {
      const double now = st_.slots[discretes[i].slot];
      if (now == before[i] || events.size() >= max_events) continue;
      events.push_back({t, m_.display_name(discretes[i].variable) + " from " + number(before[i]) +
                               " to " + number(now)});
    }
    for (size_t i = 0; i < y.size(); ++i)
      if (!std::isfinite(y[i]))
        return "at t = " + number(t) + " " + block_name(restless[0]) +
               " gave " + m_.display_name(m_.state_variables()[i]) + " the value " + number(y[i]) +
               " at an event";
  }
  std::string names;
  for (int b : restless) names += (names.empty() ? "" : ", ") + block_name(b);
  return "at t = " + number(t) + " the events did not settle: " + names + " still changed " +
         "its variables after " + std::to_string(kMaxRounds) +
         " rounds of on_event (each change must lead to a state it keeps)";
}

std::string BlockEvents::sample(int k, double t, std::vector<double>& y) {
  const int b = m_.sampled_blocks()[k];
  const BlockInstance& bi = m_.blocks()[b];
  evaluate(t, y);
  BlockValues values(st_.slots.data(), bi.slots.data());
  const double next = bi.block->sample(t, values);
  const auto& states = m_.state_slots();
  for (size_t i = 0; i < states.size(); ++i) y[i] = st_.slots[states[i]];
  if (!(next > t))
    return "the sampling time of " + block_name(b) + " did not advance: its next sample is at " +
           number(next) + ", at t = " + number(t);
  st_.next_sample[m_.discrete().size() + static_cast<size_t>(k)] = next;
  return "";
}

}  // namespace clyde::interp
