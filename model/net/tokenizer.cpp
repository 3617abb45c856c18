// Closed-vocabulary tokenizer: template words, punctuation, classes, coordinate bins, specials.
#include "model/net/tokenizer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "model/classes.h"

namespace model {

namespace {

// Every word of the docs/qa_rules.md section 5 templates and answers (lower-cased), plus punctuation.
const char* const kTemplateWords[] = {
    "what", "where", "is", "the", "closest", "to", "ego", "vehicle", "object", "at",
    "in", "front", "of", "behind", "left", "right", "can", "continue", "straight", "change",
    "lanes", "yes", "no", "(", ",", ")", "?", "."};

bool is_punct(char ch) { return ch == '(' || ch == ')' || ch == ',' || ch == '?'; }

// Parses a whole word as a number; false when it is not one.
bool parse_number(const std::string& w, double& out) {
  if (w.empty()) return false;
  char* end = nullptr;
  out = std::strtod(w.c_str(), &end);
  return end == w.c_str() + w.size() && std::isfinite(out) &&
         (std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '-' || w[0] == '+' || w[0] == '.');
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (cur.empty()) return;
    // A trailing '.' is a full stop unless the word is a number like "3."
    double v;
    if (cur.size() > 1 && cur.back() == '.' && !parse_number(cur, v)) {
      cur.pop_back();
      out.push_back(cur);
      out.push_back(".");
    } else {
      out.push_back(cur);
    }
    cur.clear();
  };
  for (char ch : text) {
    if (std::isspace(static_cast<unsigned char>(ch))) {
      flush();
    } else if (is_punct(ch)) {
      flush();
      out.emplace_back(1, ch);
    } else {
      cur.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
    }
  }
  flush();
  return out;
}

}  // namespace

UnknownWordsError::UnknownWordsError(std::vector<std::string> words)
    : std::runtime_error([&] {
        std::string m = "unknown word";
        m += words.size() == 1 ? " " : "s ";
        for (size_t i = 0; i < words.size(); ++i) m += (i ? ", '" : "'") + words[i] + "'";
        m += " (the vocabulary holds the SpatialLiDAR-QA template words, the 8 class names and "
             "coordinates on the 0.25 m grid within +-54 m)";
        return m;
      }()),
      words_(std::move(words)) {}

std::string format_bin_value(double v) {
  double q = std::round(v / Tokenizer::kBinStep) * Tokenizer::kBinStep;
  if (q > Tokenizer::kBinRange) q = Tokenizer::kBinRange;
  if (q < -Tokenizer::kBinRange) q = -Tokenizer::kBinRange;
  if (q == 0) q = 0;  // never "-0.00"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", q);
  return buf;
}

Tokenizer::Tokenizer() {
  words_ = {"<pad>", "<bos>", "<sep>", "<eos>", "<loc>"};
  for (const char* w : kTemplateWords) words_.push_back(w);
  class0_ = size();
  for (auto n : kClassNames) words_.emplace_back(n);
  bin0_ = size();
  for (int b = 0; b < kNumBins; ++b) words_.push_back(format_bin_value(-kBinRange + b * kBinStep));
}

int Tokenizer::id_of(const std::string& w) const {
  for (int i = 0; i < bin0_; ++i)
    if (words_[i] == w) return i;
  double v;
  if (parse_number(w, v)) {
    double k = (v + kBinRange) / kBinStep;
    double kr = std::round(k);
    if (std::fabs(k - kr) < 1e-9 && kr >= 0 && kr < kNumBins) return bin0_ + static_cast<int>(kr);
  }
  return -1;
}

const std::string& Tokenizer::word(int id) const { return words_.at(static_cast<size_t>(id)); }

int Tokenizer::bin_id(double v) const {
  double k = std::round(v / kBinStep) + kBinRange / kBinStep;
  if (k < 0) k = 0;
  if (k > kNumBins - 1) k = kNumBins - 1;
  return bin0_ + static_cast<int>(k);
}

double Tokenizer::bin_value(int id) const { return -kBinRange + (id - bin0_) * kBinStep; }

TokenizeResult Tokenizer::tokenize(const std::string& text) const {
  TokenizeResult r;
  for (const auto& w : split_words(text)) {
    int id = id_of(w);
    if (id < 0 || id == pad_ || id == bos_ || id == sep_ || id == eos_)
      r.unknown.push_back(w);
    else
      r.ids.push_back(id);
  }
  return r;
}

std::string Tokenizer::snap_coordinates(const std::string& text, std::vector<std::string>* changes) const {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if (std::isspace(ch) || is_punct(text[i])) {
      out += text[i++];
      continue;
    }
    size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && !is_punct(text[j])) ++j;
    std::string word = text.substr(i, j - i);
    std::string stop;  // a full stop after a number stays a full stop
    double v;
    if (word.size() > 1 && word.back() == '.' && !parse_number(word, v)) {
      word.pop_back();
      stop = ".";
    }
    if (parse_number(word, v) && id_of(word) < 0) {
      const std::string snapped = this->word(bin_id(v));
      if (changes) changes->push_back(word + " -> " + snapped);
      word = snapped;
    }
    out += word + stop;
    i = j;
  }
  return out;
}

std::vector<int> Tokenizer::encode(const std::string& text) const {
  auto r = tokenize(text);
  if (!r.unknown.empty()) throw UnknownWordsError(r.unknown);
  return r.ids;
}

std::string Tokenizer::decode(const std::vector<int>& ids) const {
  std::string out;
  bool no_space = true;
  for (int id : ids) {
    const std::string& w = word(id);
    bool tight_left = w == "," || w == ")" || w == "?" || w == ".";
    if (!no_space && !tight_left) out += ' ';
    out += w;
    no_space = w == "(";
  }
  return out;
}

}  // namespace model
