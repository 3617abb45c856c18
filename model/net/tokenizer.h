// The closed vocabulary of SpatialLiDAR-LM (docs/model.md) and its tokenizer.
// Words outside the vocabulary are reported by name, never guessed; torch-free.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace model {

// Thrown when a question holds words the vocabulary does not know; words() names them.
class UnknownWordsError : public std::runtime_error {
 public:
  explicit UnknownWordsError(std::vector<std::string> words);
  const std::vector<std::string>& words() const { return words_; }

 private:
  std::vector<std::string> words_;
};

struct TokenizeResult {
  std::vector<int> ids;               // ids of the known words, in order
  std::vector<std::string> unknown;   // words not in the vocabulary (empty = all known)
};

// Vocabulary layout: specials, template words and punctuation, the 8 class names,
// 433 coordinate-bin tokens (-54.00 .. 54.00 in 0.25 m steps, docs/qa_rules.md section 2).
class Tokenizer {
 public:
  static constexpr int kNumBins = 433;
  static constexpr double kBinStep = 0.25;
  static constexpr double kBinRange = 54.0;

  Tokenizer();

  int size() const { return static_cast<int>(words_.size()); }
  const std::vector<std::string>& words() const { return words_; }

  // Splits on spaces and punctuation "( , ) ? ."; lower-cases words. Numbers are
  // coordinate-bin tokens when they lie on the 0.25 m grid inside +-54 m, otherwise unknown.
  TokenizeResult tokenize(const std::string& text) const;
  // Same, but throws UnknownWordsError when anything is unknown.
  std::vector<int> encode(const std::string& text) const;
  // `text` with every number that is not a bin token (off the 0.25 m grid, or beyond +-54 m)
  // replaced by its nearest bin ("-7.11" -> "-7.00", "60" -> "54.00", the rounding of
  // docs/qa_rules.md section 2); each change is appended to `changes` as "-7.11 -> -7.00".
  std::string snap_coordinates(const std::string& text, std::vector<std::string>* changes) const;
  // Words joined back into text ("truck <loc>", "(3.25, -10.50)" spacing as in docs/qa_rules.md).
  std::string decode(const std::vector<int>& ids) const;

  int id_of(const std::string& word) const;  // -1 when unknown
  const std::string& word(int id) const;

  int pad_id() const { return pad_; }
  int bos_id() const { return bos_; }
  int sep_id() const { return sep_; }   // between question and answer
  int eos_id() const { return eos_; }
  int loc_id() const { return loc_; }

  bool is_bin(int id) const { return id >= bin0_ && id < bin0_ + kNumBins; }
  int bin_id(double v) const;           // nearest bin of v, clamped to +-54 m (docs/qa_rules.md q(v))
  double bin_value(int id) const;       // metres of a bin token
  bool is_class(int id) const { return id >= class0_ && id < class0_ + 8; }
  int class_id(int class_index) const { return class0_ + class_index; }
  int class_index_of(int id) const { return is_class(id) ? id - class0_ : -1; }

 private:
  std::vector<std::string> words_;
  int pad_ = 0, bos_ = 1, sep_ = 2, eos_ = 3, loc_ = 4;
  int class0_ = 0, bin0_ = 0;
};

// docs/qa_rules.md section 2: "3.25", "-0.50", "0.00" (never "-0.00").
std::string format_bin_value(double v);

}  // namespace model
