// TripleBuffer<T>: wait-free hand-over of the newest value from one writer to one reader on
// another core. Neither side ever blocks or spins: each owns one slot, and a third ("middle")
// slot is swapped with one atomic exchange per write or per fresh read.
//
// The seed paper guards its shared state with a mutex; here the 400 Hz control task can never
// be delayed by the communication task, whatever that task is doing.
//
// Memory order: the writer's exchange releases the slot it filled; the reader's exchange
// acquires it. T must be trivially copyable (it is copied by value into and out of the slots).
#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace swiftlet {

template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "TripleBuffer copies T as plain data");

 public:
  // Writer side (one thread only).
  void write(const T& value) {
    slots_[back_].value = value;
    const std::uint32_t previous = middle_.exchange(back_ | kFreshBit, std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
  }

  // Reader side (one thread only). Takes the newest value if one was written since the last
  // read; returns true when `out` was updated by a new value.
  bool read(T& out) {
    if ((middle_.load(std::memory_order_relaxed) & kFreshBit) == 0) {
      if (has_value_) out = slots_[front_].value;
      return false;
    }
    const std::uint32_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    has_value_ = true;
    out = slots_[front_].value;
    return true;
  }

  // True once the reader has taken at least one value.
  bool has_value() const { return has_value_; }

 private:
  static constexpr std::uint32_t kIndexMask = 0x3u;
  static constexpr std::uint32_t kFreshBit = 0x4u;

  // Each slot on its own cache line so the two cores do not false-share.
  struct alignas(64) Slot {
    T value{};
  };
  Slot slots_[3];
  alignas(64) std::atomic<std::uint32_t> middle_{1};
  alignas(64) std::uint32_t back_ = 0;   // writer-owned
  alignas(64) std::uint32_t front_ = 2;  // reader-owned
  bool has_value_ = false;               // reader-owned
};

}  // namespace swiftlet
