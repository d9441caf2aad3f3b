#pragma once
// A bump arena for CGAL's pointer-based meshes (internal to core/src/curve_skeleton.cpp).
//
// Why: CGAL's mean curvature flow keeps its meso skeleton in a Polyhedron_3, whose vertices, halfedges and
// faces are allocated one by one, and its remeshing collapses short edges in the order of a
// std::set<edge_descriptor>, that is by the ADDRESSES of the halfedges. With the general heap those depend on
// what the process allocated and freed before, so the same mesh gave a different curve skeleton (202 to 215
// nodes on the triceratops) from one call to the next in one process, and with it a different body plan.
// Within an arena the addresses grow in allocation order, so the order is the (deterministic) order of
// creation: the same mesh gives the same curve skeleton, always.
//
// Use: `#define CGAL_ALLOCATOR(T) zoo::detail::ArenaAllocator<T>` before any CGAL header, and keep a
// FlowArena alive (on the same thread) around every CGAL object that allocates through it. Memory is
// returned only when the arena ends; one contiguous block (reserved up front, its pages touched only as they
// are used) keeps the addresses monotone. When it is full, allocation falls back to the heap (correct, but
// then not repeatable) and `overflowed()` says so.
#include <cstddef>
#include <memory>
#include <new>
#include <utility>

namespace zoo::detail {

class FlowArena {
 public:
  explicit FlowArena(std::size_t capacity_bytes);
  ~FlowArena();
  FlowArena(const FlowArena&) = delete;
  FlowArena& operator=(const FlowArena&) = delete;

  /// The arena installed on this thread (the innermost), or nullptr.
  static FlowArena* current();
  /// nullptr when full.
  void* allocate(std::size_t bytes, std::size_t align);
  bool owns(const void* p) const {
    const auto* b = static_cast<const std::byte*>(p);
    return b >= block_.get() && b < block_.get() + capacity_;
  }
  std::size_t used() const { return used_; }
  bool overflowed() const { return overflowed_; }

 private:
  std::unique_ptr<std::byte[]> block_;
  std::size_t capacity_ = 0, used_ = 0;
  bool overflowed_ = false;
  FlowArena* previous_ = nullptr;
};

/// An allocator drawing from the thread's current FlowArena (the heap when there is none or it is full).
template <class T>
struct ArenaAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = ArenaAllocator<U>;
  };
  ArenaAllocator() noexcept = default;
  template <class U>
  ArenaAllocator(const ArenaAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (FlowArena* a = FlowArena::current())
      if (void* p = a->allocate(n * sizeof(T), alignof(T))) return static_cast<T*>(p);
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (FlowArena* a = FlowArena::current(); a && a->owns(p)) return;
    std::allocator<T>().deallocate(p, n);
  }
  // CGAL's In_place_list still calls the pre-C++20 members.
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  void destroy(U* p) {
    p->~U();
  }
  friend bool operator==(const ArenaAllocator&, const ArenaAllocator&) noexcept { return true; }
  friend bool operator!=(const ArenaAllocator&, const ArenaAllocator&) noexcept { return false; }
};

}  // namespace zoo::detail
