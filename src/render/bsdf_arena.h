// BsdfArena: where a material builds the BSDF of one hit (pbrt-v4's ScratchBuffer). A textured
// material evaluates its textures at the hit and constructs its BSDF here; the integrator resets
// the arena when it starts a camera sample, so every BSDF of a path (and of both BDPT sub-paths)
// lives until the sample's estimate is done. Objects are never destroyed: what is made here must
// own no resources (BSDFs hold their parameters by value).
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace ruleta::render {

class BsdfArena {
 public:
  BsdfArena() = default;
  BsdfArena(const BsdfArena&) = delete;
  BsdfArena& operator=(const BsdfArena&) = delete;

  template <class T, class... Args>
  T& make(Args&&... args) {
    static_assert(alignof(T) <= kAlign);
    void* p = allocate(sizeof(T));
    return *::new (p) T(std::forward<Args>(args)...);
  }

  // Forget everything made since the last reset; the memory is kept for the next sample.
  void reset() {
    block_ = 0;
    used_ = 0;
  }

  // The arena of the calling thread (each integrator resets it per camera sample).
  static BsdfArena& for_this_thread() {
    thread_local BsdfArena arena;
    return arena;
  }

 private:
  static constexpr std::size_t kAlign = 16;
  static constexpr std::size_t kBlock = 16 * 1024;

  void* allocate(std::size_t size) {
    size = (size + kAlign - 1) & ~(kAlign - 1);
    if (block_ < blocks_.size() && used_ + size <= blocks_[block_].size) {
      void* p = blocks_[block_].data.get() + used_;
      used_ += size;
      return p;
    }
    return allocate_slow(size);
  }
  void* allocate_slow(std::size_t size) {
    if (block_ < blocks_.size()) ++block_;  // the current block is full: the next one
    while (block_ < blocks_.size() && blocks_[block_].size < size) ++block_;
    if (block_ == blocks_.size()) {
      const std::size_t n = std::max(size, kBlock);
      Block b;
      b.data.reset(static_cast<std::byte*>(::operator new[](n, std::align_val_t(kAlign))));
      b.size = n;
      blocks_.push_back(std::move(b));
    }
    used_ = size;
    return blocks_[block_].data.get();
  }

  struct Block {
    struct Free {
      void operator()(std::byte* p) const { ::operator delete[](p, std::align_val_t(kAlign)); }
    };
    std::unique_ptr<std::byte[], Free> data;
    std::size_t size = 0;
  };
  std::vector<Block> blocks_;
  std::size_t block_ = 0, used_ = 0;
};

}  // namespace ruleta::render
