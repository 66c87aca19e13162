// Session::clone: what a user loaded and set, over a clone of the model, so
// that many independent sessions run one model without loading it again
// (the Python module's Session.clone).
#include "interpreter/compile/model.hpp"
#include "interpreter/session/session.hpp"

namespace clyde::interp {

std::unique_ptr<Session> Session::clone(std::ostream& out, std::ostream& err) const {
  if (!model_) {
    UserError e;
    e.diagnostics.error(nullptr, 0, "nothing to clone: no system is loaded (load one with syst first)");
    throw e;
  }
  auto c = std::make_unique<Session>(out, err);
  // The checked systems are never changed after checking, so the clone
  // shares them; the model's native blocks are what a run changes, so the
  // model is cloned (its variable indices stay those of the settings below).
  c->systems_ = systems_;
  c->model_ = model_->clone();
  c->parameters_ = parameters_;
  c->initial_values_ = initial_values_;
  c->store_ = store_;
  c->settings_ = settings_;
  // Parsed command files are shared the same way, never changed.
  c->macros_ = macros_;
  c->variables_ = variables_;
  return c;
}

}  // namespace clyde::interp
