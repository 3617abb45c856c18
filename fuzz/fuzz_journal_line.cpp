// libFuzzer: annotation journal lines: the checksum seal, and the entry parser behind it
// (fed both the unsealed payload and the raw text, so mutations reach it past the CRC).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/studio/annotation/journal_entry.h"
#include "app/studio/annotation/journal_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  auto parse = [](const std::string& payload) {
    try {
      app::entry_from_payload(payload, "fuzz.journal:1");
    } catch (const std::exception&) {  // JournalError, or invalid_argument from an edit
    }
  };
  if (auto payload = app::unseal_line(line)) parse(*payload);
  parse(line);
  try {
    const std::string sealed = app::seal_line(line);
    auto back = app::unseal_line(sealed.substr(0, sealed.size() - 1));
    if (!back || *back != line) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
