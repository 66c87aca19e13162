#include "interpreter/run/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "interpreter/run/simulator.hpp"

namespace clyde::interp {

unsigned sweep_threads(unsigned jobs, size_t runs) {
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>(jobs, runs)));
}

size_t run_sweep(const Model& model, const SweepPlan& plan,
                 const std::function<void(size_t, Results&&)>& finish,
                 const std::atomic<bool>* interrupt,
                 const std::function<void(const SweepProgress&)>& progress) {
  const size_t total = plan.runs.size();
  const unsigned threads = sweep_threads(plan.jobs, total);
  std::atomic<size_t> next{0}, finished{0};
  std::mutex mutex;
  std::condition_variable done;
  unsigned running = threads;
  std::exception_ptr error;  // the first exception a worker threw (not a failed run)

  auto stopped = [&] { return interrupt && interrupt->load(std::memory_order_relaxed); };
  // Clones are made here, one a thread, so that no two threads ever touch
  // the same blocks; the model passed in is only read.
  std::vector<std::shared_ptr<const Model>> clones;
  for (unsigned k = 0; k < threads; ++k) clones.push_back(model.clone());

  auto work = [&](const Model& own) {
    try {
      Simulator sim(own, plan.settings);
      RunState state;
      while (!stopped()) {
        const size_t i = next.fetch_add(1);
        if (i >= total) break;
        const SweepRun& run = plan.runs[i];
        state.valid = false;  // every run starts afresh, as `simu T0 T1` does
        Results r = sim.run(state, run.parameters, run.initial_values, plan.request, plan.store,
                            interrupt);
        if (r.interrupted) break;
        finish(i, std::move(r));
        finished.fetch_add(1);
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    --running;
    done.notify_all();
  };
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(work, std::cref(*clones[k]));
  {
    std::unique_lock lock(mutex);
    while (!done.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; }))
      if (progress) {
        lock.unlock();
        progress({finished.load(), total});
        lock.lock();
      }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress({finished.load(), total});
  return finished.load();
}

}  // namespace clyde::interp
