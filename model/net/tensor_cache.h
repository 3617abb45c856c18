// A caching CPU allocator for libtorch's tensors, so that a long evaluation or training run
// keeps a flat memory footprint.
//
// Why: every scan allocates and frees the encoder's activations again, in sizes that differ a
// little from scan to scan. With glibc's allocator the freed blocks stay in its heap, split and
// mixed with small long-lived allocations, and the heap keeps growing: `eval` on 1,000
// simulated scans peaked at ~1 GB although less than 2 MB was in use at exit. Blocks of at
// least kMinBytes are instead mapped with mmap, rounded up to a size class (quarter-octave
// steps: at most 25 % unused), and kept after their tensor is freed for the next tensor of the
// same class or of one up to 1.5x smaller. A block left unused for 4096 mapped allocations (a
// few dozen scans) is unmapped, and so is one that would take the idle blocks past the cap.
// Smaller tensors come from posix_memalign, 64-byte aligned as libtorch's own allocator does.
//
// Installed by the `spatiallidar` commands that run the network (app/cli/net_module.cpp).
// Tensors allocated before install keep their own deleter and are freed correctly.
#pragma once

#include <cstddef>
#include <cstdint>

namespace model {

struct TensorCacheStats {
  size_t live_bytes = 0;    // in blocks that back a tensor now
  size_t idle_bytes = 0;    // in blocks kept for reuse
  size_t peak_mapped = 0;   // highest live + idle
  int64_t hits = 0;         // allocations served from an idle block
  int64_t misses = 0;       // allocations that mapped a new block
};

namespace tensor_cache {

constexpr size_t kMinBytes = size_t(64) << 10;  // smaller tensors: posix_memalign

// Makes the cache libtorch's CPU allocator (idempotent). `idle_cap_bytes` bounds the idle
// blocks kept; 0 keeps the current cap (initially 1 GiB).
void install(size_t idle_cap_bytes = 0);
bool installed();
TensorCacheStats stats();
// The size a request of `bytes` (>= kMinBytes) is rounded up to.
size_t size_class(size_t bytes);
// Unmaps every idle block (for tests and for a caller that is done with the network).
void release_idle();

}  // namespace tensor_cache
}  // namespace model
