// libFuzzer: the question tokenizer and prompt builder: any text either tokenizes (known ids,
// unknown words named) or is refused; a prompt is never empty of words.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "model/net/examples.h"
#include "model/net/tokenizer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const model::Tokenizer tok;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto r = tok.tokenize(text);
  for (int id : r.ids)
    if (id < 0 || id >= tok.size()) __builtin_trap();
  if (r.unknown.empty()) tok.decode(r.ids);
  try {
    const auto ids = model::prompt_ids(text, tok);
    if (ids.size() < 3 || ids.front() != tok.bos_id() || ids.back() != tok.sep_id()) __builtin_trap();
  } catch (const model::UnknownWordsError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
