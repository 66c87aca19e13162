#include "interpreter/python/python_session.hpp"

#include <cstdio>

#include "interpreter/text/suggest.hpp"

namespace clyde::python {
namespace {

// Seventeen significant digits: the value Python passed, exactly.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

PythonSession::PythonSession() : session_(std::make_unique<interp::Session>(out_, err_)) {}

std::string PythonSession::run(const std::string& commands) {
  const std::lock_guard lock(mutex_);
  out_.str("");
  err_.str("");
  const bool ok = session_->run_commands(
      std::make_shared<const Source>("<python>", commands), false);
  std::string printed = out_.str();
  if (!ok) throw CommandError{err_.str().empty() ? "the command failed" : err_.str()};
  return printed;
}

void PythonSession::par(const std::vector<std::pair<std::string, double>>& values) {
  const std::lock_guard lock(mutex_);
  for (const auto& [name, v] : values) run("par " + name + ": " + exact(v));
}

void PythonSession::init(const std::vector<std::pair<std::string, double>>& values) {
  const std::lock_guard lock(mutex_);
  for (const auto& [name, v] : values) run("init " + name + ": " + exact(v));
}

std::shared_ptr<const interp::Results> PythonSession::simu(double t0, double t1, double dt) {
  const std::lock_guard lock(mutex_);
  const auto before = latest();
  try {
    run("simu " + exact(t0) + " " + exact(t1) + (dt > 0 ? " " + exact(dt) : std::string()));
  } catch (const CommandError& e) {
    if (auto kept = latest(); kept && kept != before && kept->failure)
      throw SimulationFailed{e.message, kept};
    throw;
  }
  auto r = latest();
  if (!r || r == before) throw CommandError{"simu kept no run"};
  return r;
}

std::shared_ptr<const interp::Results> PythonSession::latest() const {
  const std::lock_guard lock(mutex_);
  return session_->runs().empty() ? nullptr : session_->runs().back().results;
}

std::unique_ptr<PythonSession> PythonSession::clone() const {
  const std::lock_guard lock(mutex_);
  auto c = std::make_unique<PythonSession>();
  try {
    c->session_ = session_->clone(c->out_, c->err_);
  } catch (const UserError& e) {
    std::ostringstream message;
    print(message, e.diagnostics);
    throw CommandError{message.str()};
  }
  return c;
}

ColumnView column(const interp::Results& r, const std::string& name) {
  const int c = r.column_of(name);
  if (c == interp::Results::kTimeColumn) return {r.time.data(), 1};
  if (c < 0)
    throw CommandError{"run " + std::to_string(r.number) + " stored no '" + name +
                       "'; it stored " + interp::join(r.names, " ") +
                       " (choose with store before simu)"};
  return {r.data.data() + c, r.columns()};
}

}  // namespace clyde::python
