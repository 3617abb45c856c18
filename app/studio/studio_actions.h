// What the panels and keys do to the AppState: open files, select records, fit the view,
// rebuild the triage table, run the live model, label and undo. Panels call these; none of
// them draws anything.
#pragma once

#include <string>

#include "app/studio/app_state.h"

namespace app {

// Opens what the command line names and loads the recent-files list; errors go to status.
void init_state(AppState& s, const StudioArgs& args);

bool open_dataroot_action(AppState& s, const std::string& path);
bool open_qa_action(AppState& s, const std::string& path);
bool open_traces_action(AppState& s, int side, const std::string& path);
bool open_checkpoint_action(AppState& s, int side, const std::string& path);
// Starts `command` as the side's backend (on its worker: the hello's outcome comes by poll_live).
void open_backend_action(AppState& s, int side, const std::string& command);
// Stops the side's backend and starts it again (the button in the Live panel).
void restart_backend_action(AppState& s, int side);

// The record selected (null when none) and the trace shown on `side` for it: the live
// answer when it is for this record, else the trace file's.
const model::QaRecord* selected_record(const AppState& s);
const model::Trace* side_trace(const AppState& s, int side);

void select_record(AppState& s, int record_index);
// J / K: the next / previous row of the filtered, sorted table.
void select_relative(AppState& s, int step);
void select_by_id(AppState& s, const std::string& id);

// Fits the view to the scan (or the record's objects when there is no scan).
void fit_view(AppState& s);

// Recomputes rows (after data or label changes) and the filtered view.
void refresh_triage(AppState& s);
void apply_triage_filter(AppState& s);

// Queues the side's live source (checkpoint or backend) on the selected record's question
// (question = "") or on `question`; the answer comes later, by poll_live.
void run_live(AppState& s, int side, const std::string& question);
// Takes what the live workers finished (each frame; never waits) into the sides' answers and
// errors, and prints each outcome on stderr. True when anything came.
bool poll_live(AppState& s);
// Waits until the side's worker has nothing left to do and takes its results (start-up only).
void wait_live(AppState& s, int side);
// One line on side `side`'s last live run: the answer and what its trace holds (proposals with
// alpha, N_ref with beta, point tokens with a_i) and the times, or the error and unknown words.
std::string live_summary(const AppState& s, int side);

void undo_action(AppState& s);
void redo_action(AppState& s);

}  // namespace app
