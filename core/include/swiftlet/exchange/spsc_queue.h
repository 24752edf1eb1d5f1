// SpscQueue<T, N>: a wait-free single-producer single-consumer ring of N - 1 usable slots, for
// requests that must not be lost (parameter get/set) between the comms and control tasks. Like
// TripleBuffer, neither side ever blocks: a full queue refuses the push.
#pragma once

#include <atomic>
#include <cstddef>
#include <type_traits>

namespace swiftlet {

template <typename T, std::size_t N>
class SpscQueue {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  bool push(const T& v) {  // producer only
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) & (N - 1);
    if (next == tail_.load(std::memory_order_acquire)) return false;  // full
    slots_[head] = v;
    head_.store(next, std::memory_order_release);
    return true;
  }
  bool can_push() const {  // producer only: a push now would succeed
    const std::size_t next = (head_.load(std::memory_order_relaxed) + 1) & (N - 1);
    return next != tail_.load(std::memory_order_acquire);
  }
  std::size_t writable() const {  // producer only: pushes that would succeed now (at least)
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    return (tail + N - 1 - head) & (N - 1);
  }
  bool pop(T& out) {  // consumer only
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;  // empty
    out = slots_[tail];
    tail_.store((tail + 1) & (N - 1), std::memory_order_release);
    return true;
  }
  static constexpr std::size_t capacity() { return N - 1; }

 private:
  T slots_[N]{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace swiftlet
