#pragma once
// A tiny job pool for independent runs (sweep points, stability cases): task(i) for i in [0, n),
// indices handed out in order to `jobs` threads (the caller's thread is one of them). A task that
// throws does not stop the others; the first exception is rethrown once every thread has finished.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shaker {

inline void run_jobs(std::size_t n, int jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::mutex guard;
  std::exception_ptr error;
  auto worker = [&]() {
    for (std::size_t i; (i = next++) < n;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(guard);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace shaker
