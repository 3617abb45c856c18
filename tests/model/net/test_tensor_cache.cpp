// The caching CPU allocator (model/net/tensor_cache.h): a freed block serves the next tensor of
// its size class, the classes waste at most a quarter, idle blocks stay under the cap, small
// tensors and raw allocations work, and the network computes the same with it.
#include <gtest/gtest.h>

#include <c10/core/CPUAllocator.h>
#include <torch/torch.h>

#include "model/net/tensor_cache.h"

namespace {

using model::tensor_cache::kMinBytes;
using model::tensor_cache::size_class;

TEST(TensorCache, SizeClassesAreQuarterOctavesAndWasteAtMostAQuarter) {
  EXPECT_EQ(size_class(kMinBytes), kMinBytes);
  EXPECT_EQ(size_class(kMinBytes + 1), kMinBytes + kMinBytes / 4);
  EXPECT_EQ(size_class(size_t(1) << 20), size_t(1) << 20);
  EXPECT_EQ(size_class((size_t(1) << 20) + 1), (size_t(5) << 20) / 4);
  EXPECT_EQ(size_class((size_t(7) << 20) / 4 + 1), size_t(2) << 20);
  for (size_t b = kMinBytes; b < (size_t(64) << 20); b = b * 9 / 8 + 4097) {
    const size_t c = size_class(b);
    EXPECT_GE(c, b);
    EXPECT_LE(c, b + b / 4) << b;
    EXPECT_EQ(size_class(c), c) << "a class is its own class: " << c;
  }
}

TEST(TensorCache, AFreedBlockServesTheNextTensorOfItsClass) {
  model::tensor_cache::install();
  ASSERT_TRUE(model::tensor_cache::installed());
  const auto before = model::tensor_cache::stats();
  void* first = nullptr;
  {
    torch::Tensor t = torch::ones({1 << 20});  // 4 MiB of floats
    first = t.data_ptr();
    EXPECT_EQ(reinterpret_cast<uintptr_t>(first) % 64, 0u);
    EXPECT_GE(model::tensor_cache::stats().live_bytes, before.live_bytes + (size_t(4) << 20));
  }
  const auto freed = model::tensor_cache::stats();
  EXPECT_EQ(freed.live_bytes, before.live_bytes);
  EXPECT_GE(freed.idle_bytes, size_t(4) << 20);
  // A little smaller, the same class: the same block, not a new mapping.
  torch::Tensor u = torch::arange(0, (1 << 20) - 1000, torch::kFloat32);
  EXPECT_EQ(u.data_ptr(), first);
  EXPECT_EQ(model::tensor_cache::stats().hits, freed.hits + 1);
  // The reused block holds what was written, not the old ones.
  const double n = (1 << 20) - 1000;
  EXPECT_DOUBLE_EQ(u.sum(torch::kFloat64).item<double>(), n * (n - 1) / 2);
}

TEST(TensorCache, IdleBlocksStayUnderTheCapAndCanBeReleased) {
  model::tensor_cache::install(size_t(8) << 20);
  model::tensor_cache::release_idle();
  {
    std::vector<torch::Tensor> ts;
    for (int i = 0; i < 4; ++i) ts.push_back(torch::zeros({1 << 20}));  // 4 x 4 MiB live
    EXPECT_GE(model::tensor_cache::stats().live_bytes, size_t(16) << 20);
  }
  EXPECT_LE(model::tensor_cache::stats().idle_bytes, size_t(8) << 20) << "two kept, two unmapped";
  EXPECT_GE(model::tensor_cache::stats().idle_bytes, size_t(8) << 20);
  model::tensor_cache::release_idle();
  EXPECT_EQ(model::tensor_cache::stats().idle_bytes, 0u);
  model::tensor_cache::install(size_t(1) << 30);  // back to the default cap for later tests
}

TEST(TensorCache, SmallTensorsAndRawAllocationsWork) {
  model::tensor_cache::install();
  const size_t live = model::tensor_cache::stats().live_bytes;
  torch::Tensor small = torch::full({100}, 2.5f);
  EXPECT_FLOAT_EQ(small.sum().item<float>(), 250.0f);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(small.data_ptr()) % 64, 0u);
  EXPECT_EQ(model::tensor_cache::stats().live_bytes, live) << "small tensors are not mapped blocks";
  c10::Allocator* a = c10::GetCPUAllocator();
  for (size_t n : {size_t(0), size_t(17), kMinBytes, size_t(3) << 20}) {
    void* p = a->raw_allocate(n);
    ASSERT_NE(p, nullptr);
    if (n) static_cast<char*>(p)[n - 1] = 1;
    a->raw_deallocate(p);
  }
}

TEST(TensorCache, ANetworkComputesTheSameWithIt) {
  // Computed first with whatever allocator is current, then again after install: equal.
  torch::manual_seed(3);
  torch::nn::Sequential net(torch::nn::Linear(256, 512), torch::nn::ReLU(), torch::nn::Linear(512, 64));
  torch::Tensor x = torch::randn({1024, 256});
  const torch::Tensor y0 = net->forward(x).clone();
  model::tensor_cache::install();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(torch::equal(net->forward(x), y0));
}

}  // namespace
