// Fixed-capacity FIFO (no heap), used by the in-memory transports and the COBS link.
#pragma once
#include <cstddef>

namespace dz::hal {

template <typename T, std::size_t N>
class Ring {
  static_assert(N > 0, "Ring needs a capacity");

 public:
  bool push(const T& v) {
    if (size_ == N) return false;
    items_[(head_ + size_) % N] = v;
    ++size_;
    return true;
  }
  // Pointer to the oldest item, or nullptr when empty.
  const T* front() const { return size_ == 0 ? nullptr : &items_[head_]; }
  T* front() { return size_ == 0 ? nullptr : &items_[head_]; }
  bool pop() {
    if (size_ == 0) return false;
    head_ = (head_ + 1) % N;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }
  std::size_t room() const { return N - size_; }
  bool empty() const { return size_ == 0; }
  static constexpr std::size_t capacity() { return N; }
  // The i-th oldest item (i < size()).
  const T& at(std::size_t i) const { return items_[(head_ + i) % N]; }

 private:
  T items_[N] = {};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace dz::hal
