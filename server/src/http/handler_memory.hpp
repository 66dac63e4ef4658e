// Room for one asynchronous operation at a time, as in Asio's allocation
// example: a WebSocket session has at most one write in flight, so the write's
// operation can live in the session instead of going through malloc each time.
// (Asio's per-thread cache keeps two blocks; a frame starts a write for every
// viewer on the strand before any completes, so it misses.) A second
// allocation while the first is live, or a larger one, falls back to operator
// new.
//
// Threading: an operation's memory is released before its handler is invoked
// (Asio's and Beast's rule), and the next write is started by that handler on
// the session's strand, so allocate() and deallocate() never overlap.
#pragma once

#include <cstddef>
#include <new>

namespace soda::server::http {

class handler_memory {
 public:
  handler_memory() = default;
  handler_memory(const handler_memory&) = delete;
  handler_memory& operator=(const handler_memory&) = delete;

  void* allocate(std::size_t size) {
    if (!in_use_ && size <= sizeof(storage_)) {
      in_use_ = true;
      return &storage_;
    }
    return ::operator new(size);
  }

  void deallocate(void* p) {
    if (p == &storage_) {
      in_use_ = false;
    } else {
      ::operator delete(p);
    }
  }

 private:
  alignas(std::max_align_t) unsigned char storage_[1024];
  bool in_use_ = false;
};

template <typename T>
class handler_allocator {
 public:
  using value_type = T;

  explicit handler_allocator(handler_memory& memory) noexcept : memory_(&memory) {}
  template <typename U>
  handler_allocator(const handler_allocator<U>& other) noexcept : memory_(other.memory_) {}

  T* allocate(std::size_t n) const { return static_cast<T*>(memory_->allocate(sizeof(T) * n)); }
  void deallocate(T* p, std::size_t) const { memory_->deallocate(p); }

  template <typename U>
  bool operator==(const handler_allocator<U>& other) const noexcept {
    return memory_ == other.memory_;
  }

 private:
  template <typename>
  friend class handler_allocator;
  handler_memory* memory_;
};

}  // namespace soda::server::http
