// libFuzzer: figure recipes (JSON): every accepted value must be one a figure can use.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "viz/recipe.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const viz::Recipe r = viz::parse_recipe(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const viz::FigureOptions& o = r.options;
    if (!(o.extent_m >= 0 && o.extent_m <= 500) || o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
      __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
