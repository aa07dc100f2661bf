// An allocator whose value-initialisation leaves trivial elements as they come
// (std::vector<float, UninitializedAllocator<float>> v(n) writes nothing): for a buffer that
// is filled in full right after, by several threads, so that each first touches the part it
// fills instead of one thread zeroing (and faulting in) all of it first.
#pragma once
#include <memory>
#include <new>
#include <type_traits>

namespace aspectlab {

template <class T>
struct UninitializedAllocator : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;  // default-, not value-initialised
  }
  // Anything constructed from arguments goes through std::allocator_traits' std::construct_at.
};

}  // namespace aspectlab
