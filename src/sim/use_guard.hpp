// Private: one thread at a time inside a Simulator (simulator.cpp).
#pragma once

#include <atomic>
#include <stdexcept>
#include <thread>

namespace hyperspring {

/// One thread at a time: another thread entering while one is inside gets std::runtime_error
/// (the same thread may nest: run() calls step(), an observer may call scan()).
class UseGuard {
 public:
  explicit UseGuard(std::atomic<std::thread::id>& owner) : owner_(owner) {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id none{};
    if (owner_.load() == me) return;
    if (!owner_.compare_exchange_strong(none, me))
      throw std::runtime_error("Simulator is in use by another thread: one Simulator must not be stepped, run or "
                               "read from two threads at once (use one Simulator per thread)");
    owns_ = true;
  }
  ~UseGuard() {
    if (owns_) owner_.store(std::thread::id{});
  }
  UseGuard(const UseGuard&) = delete;
  UseGuard& operator=(const UseGuard&) = delete;

 private:
  std::atomic<std::thread::id>& owner_;
  bool owns_ = false;
};

}  // namespace hyperspring
