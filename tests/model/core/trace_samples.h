// Traces for the trace tests: a small self-contained one, and scans with several questions
// each (random tokens, proposals and scores; hops and an offset on some).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "model/trace.h"

namespace test_traces {

model::Trace small_trace();
// A scan with random tokens and proposals, and `n` questions on it with random scores;
// the first question is one without PRL (no proposals), as object identification is.
std::vector<model::Trace> scan_traces(const std::string& token, int n, std::mt19937& rng);
// Two scans (4 and 3 questions) and small_trace() (no sample token: written self-contained).
std::vector<model::Trace> mixed_set();

}  // namespace test_traces
