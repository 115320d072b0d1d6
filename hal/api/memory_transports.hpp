// In-memory transports: two connected endpoints with bounded queues and fault injection, for
// the HAL's and the firmware's tests and for replay. Target-safe (fixed storage, no heap).
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/byte_stream.hpp"
#include "hal/api/can.hpp"
#include "hal/api/datagram.hpp"
#include "hal/api/ring.hpp"
#include "hal/api/status.hpp"

namespace dz::hal {

// Fault injection shared by every in-memory endpoint: the next `count` transmit calls answer
// `status` and transmit nothing.
struct InjectedFault {
  std::size_t count = 0;
  Status status = Status::IoError;
  bool take(Status& out) {
    if (count == 0) return false;
    --count;
    out = status;
    return true;
  }
};

// The queues one endpoint sends into and receives from, and its fault injection.
template <typename Queue>
class MemoryWiring {
 public:
  void attach(Queue* tx, Queue* rx) {
    tx_ = tx;
    rx_ = rx;
  }
  InjectedFault fault;

 protected:
  Queue* tx_ = nullptr;
  Queue* rx_ = nullptr;
};

// Two endpoints joined by two queues (a -> b and b -> a). Endpoint::attach(tx, rx) wires one.
template <typename Endpoint, typename Queue>
class MemoryPair {
 public:
  MemoryPair() {
    a_.attach(&ab_, &ba_);
    b_.attach(&ba_, &ab_);
  }
  MemoryPair(const MemoryPair&) = delete;
  MemoryPair& operator=(const MemoryPair&) = delete;
  Endpoint& a() { return a_; }
  Endpoint& b() { return b_; }

 private:
  Queue ab_;
  Queue ba_;
  Endpoint a_;
  Endpoint b_;
};

// ---- CAN ----
template <std::size_t Depth>
class MemoryCanEndpoint final : public CanTransport, public MemoryWiring<Ring<CanFrame, Depth>> {
  using Base = MemoryWiring<Ring<CanFrame, Depth>>;
  using Base::rx_;
  using Base::tx_;

 public:
  using Base::fault;
  Status send(const CanFrame& frame) override {
    if (can_frame_check(frame) != Status::Ok) return Status::InvalidArgument;
    Status injected = Status::Ok;
    if (fault.take(injected)) return injected;
    return tx_->push(frame) ? Status::Ok : Status::Full;
  }
  Status flush() override { return Status::Ok; }
  Status receive(CanFrame& frame) override {
    const CanFrame* f = rx_->front();
    if (f == nullptr) return Status::Empty;
    frame = *f;
    rx_->pop();
    return Status::Ok;
  }
};
template <std::size_t Depth>
using MemoryCanBus = MemoryPair<MemoryCanEndpoint<Depth>, Ring<CanFrame, Depth>>;

// ---- datagrams ----
template <std::size_t MaxBytes>
struct StoredDatagram {
  std::size_t len = 0;
  std::uint8_t bytes[MaxBytes] = {};
};

template <std::size_t Depth, std::size_t MaxBytes>
class MemoryDatagramEndpoint final : public DatagramTransport,
                                     public MemoryWiring<Ring<StoredDatagram<MaxBytes>, Depth>> {
  static_assert(MaxBytes <= kMaxDatagramBytes, "datagrams are at most kMaxDatagramBytes");
  using Base = MemoryWiring<Ring<StoredDatagram<MaxBytes>, Depth>>;
  using Base::rx_;
  using Base::tx_;

 public:
  using Base::fault;
  Status send(const std::uint8_t* data, std::size_t len) override {
    if (data == nullptr && len != 0) return Status::InvalidArgument;
    if (len > MaxBytes) return Status::TooLarge;
    Status injected = Status::Ok;
    if (fault.take(injected)) return injected;
    if (tx_->room() == 0) return Status::Full;
    StoredDatagram<MaxBytes> d;
    d.len = len;
    for (std::size_t i = 0; i < len; ++i) d.bytes[i] = data[i];  // bound: MaxBytes
    tx_->push(d);
    return Status::Ok;
  }
  Status receive(std::uint8_t* buf, std::size_t cap, std::size_t& len) override {
    len = 0;
    const StoredDatagram<MaxBytes>* d = rx_->front();
    if (d == nullptr) return Status::Empty;
    if (d->len > cap) {
      rx_->pop();
      return Status::TooLarge;
    }
    if (buf == nullptr && d->len != 0) return Status::InvalidArgument;
    for (std::size_t i = 0; i < d->len; ++i) buf[i] = d->bytes[i];  // bound: MaxBytes
    len = d->len;
    rx_->pop();
    return Status::Ok;
  }
};
// MaxBytes: longest datagram carried (storage is Depth * MaxBytes per direction).
template <std::size_t Depth, std::size_t MaxBytes>
using MemoryDatagramLink =
    MemoryPair<MemoryDatagramEndpoint<Depth, MaxBytes>, Ring<StoredDatagram<MaxBytes>, Depth>>;

// ---- byte stream ----
// Queue of one direction of a byte stream plus the stream's closed flag.
template <std::size_t Capacity>
struct StreamQueue {
  Ring<std::uint8_t, Capacity> bytes;
  bool closed = false;  // set on both directions by close()
};

template <std::size_t Capacity>
class MemoryStreamEndpoint final : public ByteStream, public MemoryWiring<StreamQueue<Capacity>> {
  using Base = MemoryWiring<StreamQueue<Capacity>>;
  using Base::rx_;
  using Base::tx_;

 public:
  using Base::fault;
  Status write(const std::uint8_t* data, std::size_t len, std::size_t& written) override {
    written = 0;
    if (data == nullptr && len != 0) return Status::InvalidArgument;
    if (tx_->closed) return Status::Closed;
    if (len == 0) return Status::Ok;
    Status injected = Status::Ok;
    if (fault.take(injected)) return injected;
    std::size_t n = len < max_chunk ? len : max_chunk;
    if (n > tx_->bytes.room()) n = tx_->bytes.room();
    if (n == 0) return Status::Full;
    for (std::size_t i = 0; i < n; ++i) tx_->bytes.push(data[i]);  // bound: Capacity
    written = n;
    return Status::Ok;
  }
  Status read(std::uint8_t* buf, std::size_t cap, std::size_t& got) override {
    got = 0;
    if (buf == nullptr && cap != 0) return Status::InvalidArgument;
    std::size_t n = cap < rx_->bytes.size() ? cap : rx_->bytes.size();
    for (std::size_t i = 0; i < n; ++i) {  // bound: Capacity
      buf[i] = *rx_->bytes.front();
      rx_->bytes.pop();
    }
    got = n;
    if (n > 0) return Status::Ok;
    return rx_->closed ? Status::Closed : Status::Empty;
  }
  // Closes the stream both ways: writes answer Closed, reads drain what is left, then Closed.
  void close() {
    tx_->closed = true;
    rx_->closed = true;
  }
  // Largest number of bytes one write() accepts (simulates a stream taking part of a write).
  std::size_t max_chunk = Capacity;
};
template <std::size_t Capacity>
using MemoryByteStream = MemoryPair<MemoryStreamEndpoint<Capacity>, StreamQueue<Capacity>>;

}  // namespace dz::hal
