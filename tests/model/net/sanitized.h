// Under ASan + UBSan (scripts/test.sh) a training step is ~7x slower: the training tests then
// train a fraction of their steps and check everything but how much the model learned.
#pragma once

namespace model::testing {
#ifdef SL_SANITIZED_BUILD
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
}  // namespace model::testing
