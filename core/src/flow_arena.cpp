// The bump arena behind CGAL's meso skeleton (flow_arena.h).
#include "flow_arena.h"

#include <cstdint>

namespace zoo::detail {
namespace {
thread_local FlowArena* g_current = nullptr;
}

FlowArena::FlowArena(std::size_t capacity_bytes)
    : block_(std::make_unique_for_overwrite<std::byte[]>(capacity_bytes)),
      capacity_(capacity_bytes),
      previous_(g_current) {
  g_current = this;
}

FlowArena::~FlowArena() { g_current = previous_; }

FlowArena* FlowArena::current() { return g_current; }

void* FlowArena::allocate(std::size_t bytes, std::size_t align) {
  const auto base = reinterpret_cast<std::uintptr_t>(block_.get());
  std::size_t offset = used_;
  const std::uintptr_t misalign = (base + offset) % align;
  if (misalign != 0) offset += align - misalign;
  if (offset > capacity_ || bytes > capacity_ - offset) {
    overflowed_ = true;
    return nullptr;
  }
  used_ = offset + bytes;
  return block_.get() + offset;
}

}  // namespace zoo::detail
