#include "model/net/tensor_cache.h"

#include <sys/mman.h>

#include <c10/core/Allocator.h>
#include <c10/core/CPUAllocator.h>
#include <c10/util/Exception.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <mutex>
#include <vector>

namespace model {
namespace {

// Every block starts with this header; the tensor's data follow it, 64-byte aligned as
// libtorch's own allocator aligns them. DataPtr's context is the data pointer itself, so
// raw_allocate / raw_deallocate work too.
struct alignas(64) Header {
  size_t size_class;  // 0: a small block from posix_memalign, else the mapped class
};
constexpr size_t kHeader = sizeof(Header);
static_assert(kHeader == 64, "the header keeps the data 64-byte aligned");

Header* header_of(void* data) { return reinterpret_cast<Header*>(static_cast<char*>(data) - kHeader); }

class CachingAllocator final : public c10::Allocator {
 public:
  c10::DataPtr allocate(size_t n) const override {
    void* base = n < tensor_cache::kMinBytes ? allocate_small(n) : allocate_mapped(tensor_cache::size_class(n));
    void* data = static_cast<char*>(base) + kHeader;
    return {data, data, &release, c10::Device(c10::DeviceType::CPU)};
  }
  c10::DeleterFnPtr raw_deleter() const override { return &release; }

  void set_cap(size_t cap) {
    std::lock_guard<std::mutex> lk(mu_);
    cap_ = cap;
  }
  TensorCacheStats stats() const {
    std::lock_guard<std::mutex> lk(mu_);
    return stats_;
  }
  void release_idle() {
    std::lock_guard<std::mutex> lk(mu_);
    for (auto& [cls, blocks] : idle_) {
      for (const Idle& b : blocks) ::munmap(b.block, mapping_bytes(cls));
      stats_.idle_bytes -= cls * blocks.size();
    }
    idle_.clear();
  }

 private:
  static size_t mapping_bytes(size_t cls) { return cls + kHeader; }

  static void* allocate_small(size_t n) {
    void* p = nullptr;
    if (posix_memalign(&p, 64, n + kHeader) != 0)
      TORCH_CHECK(false, "tensor cache: out of memory allocating ", n, " bytes");
    static_cast<Header*>(p)->size_class = 0;
    return p;
  }

  // An idle block of the class, or of a larger one up to 1.5x (the scans' tensors grow and
  // shrink a little); else a new mapping.
  void* allocate_mapped(size_t cls) const {
    {
      std::lock_guard<std::mutex> lk(mu_);
      if (++tick_ % kSweepEvery == 0) unmap_unused();
      auto it = idle_.lower_bound(cls);
      if (it != idle_.end() && it->first <= cls + cls / 2) {
        void* b = it->second.back().block;
        const size_t got = it->first;
        it->second.pop_back();
        if (it->second.empty()) idle_.erase(it);
        stats_.idle_bytes -= got;
        stats_.live_bytes += got;
        ++stats_.hits;
        return b;
      }
    }
    void* b = ::mmap(nullptr, mapping_bytes(cls), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (b == MAP_FAILED) TORCH_CHECK(false, "tensor cache: out of memory mapping a block of ", cls, " bytes");
    static_cast<Header*>(b)->size_class = cls;
    std::lock_guard<std::mutex> lk(mu_);
    stats_.live_bytes += cls;
    stats_.peak_mapped = std::max(stats_.peak_mapped, stats_.live_bytes + stats_.idle_bytes);
    ++stats_.misses;
    return b;
  }

  static void release(void* data);
  void give_back(Header* h) {
    const size_t cls = h->size_class;
    std::unique_lock<std::mutex> lk(mu_);
    stats_.live_bytes -= cls;
    if (stats_.idle_bytes + cls <= cap_) {
      idle_[cls].push_back({h, tick_});
      stats_.idle_bytes += cls;
      return;
    }
    lk.unlock();
    ::munmap(h, mapping_bytes(cls));
  }

  // Unmaps the blocks that sat idle through the last kUnusedAfter mapped allocations (a few
  // dozen scans of an eval): a block the largest scan so far needed is not kept for ever.
  void unmap_unused() const {
    for (auto it = idle_.begin(); it != idle_.end();) {
      auto& blocks = it->second;
      const size_t cls = it->first;
      const auto old = std::remove_if(blocks.begin(), blocks.end(), [&](const Idle& b) {
        if (tick_ - b.since < kUnusedAfter) return false;
        ::munmap(b.block, mapping_bytes(cls));
        stats_.idle_bytes -= cls;
        return true;
      });
      blocks.erase(old, blocks.end());
      it = blocks.empty() ? idle_.erase(it) : std::next(it);
    }
  }

  struct Idle {
    void* block;
    int64_t since;  // tick_ when it was freed
  };
  static constexpr int64_t kSweepEvery = 256;
  static constexpr int64_t kUnusedAfter = 4096;

  mutable std::mutex mu_;
  mutable std::map<size_t, std::vector<Idle>> idle_;  // by class; most recently freed last
  mutable TensorCacheStats stats_;
  mutable int64_t tick_ = 0;  // mapped allocations so far
  size_t cap_ = size_t(1) << 30;
};

// Never destroyed: tensors may outlive every static object (the process's exit).
CachingAllocator& instance() {
  static CachingAllocator* a = new CachingAllocator();
  return *a;
}

void CachingAllocator::release(void* data) {
  if (!data) return;
  Header* h = header_of(data);
  if (h->size_class == 0) {
    std::free(h);
    return;
  }
  instance().give_back(h);
}

std::once_flag g_installed_once;
bool g_installed = false;

}  // namespace

namespace tensor_cache {

size_t size_class(size_t bytes) {
  if (bytes <= kMinBytes) return kMinBytes;
  size_t octave = kMinBytes;
  while (octave <= bytes / 2) octave *= 2;  // the largest power of two times kMinBytes <= bytes
  const size_t step = octave / 4;
  return (bytes + step - 1) / step * step;
}

void install(size_t idle_cap_bytes) {
  if (idle_cap_bytes) instance().set_cap(idle_cap_bytes);
  std::call_once(g_installed_once, [] {
    // Priority 1: above the default allocator's registration (0), so it is the one used.
    c10::SetCPUAllocator(&instance(), 1);
    g_installed = true;
  });
}

bool installed() { return g_installed; }
TensorCacheStats stats() { return instance().stats(); }
void release_idle() { instance().release_idle(); }

}  // namespace tensor_cache
}  // namespace model
