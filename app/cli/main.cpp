// `spatiallidar`: the command-line front end (simulate / info / qa / train / eval / render).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"sim", app::cmd_sim, "simulate a nuScenes-layout LiDAR dataset"},
    {"info", app::cmd_info, "summarise what a dataroot holds and every problem found"},
    {"qa", app::cmd_qa, "generate SpatialLiDAR-QA records (JSONL)"},
    {"render", app::cmd_render, "render a figure to PNG without a display"},
    {"export-vtp", app::cmd_export_vtp, "export a scan (and trace) as VTK .vtp for ParaView"},
    {"pretrain-encoder", app::cmd_pretrain_encoder, "pretrain the point encoder on per-point labels"},
    {"train", app::cmd_train, "train SpatialLiDAR-LM"},
    {"eval", app::cmd_eval, "evaluate a checkpoint on QA records"},
    {"ask", app::cmd_ask, "answer one typed question about a scan"},
    {"check-traces", app::cmd_check_traces, "check a traces file: every problem as file:line: field"},
    {"score", app::cmd_score, "the eval tables for any model's traces file"},
    {"serve", app::cmd_serve, "the model behind the backend protocol (JSON lines on stdin/stdout)"},
    {"realism", app::cmd_realism, "compare a simulated world with a real one (statistics + figure)"},
    {"merge-reports", app::cmd_merge_reports, "combine the reports of eval --shard i/n into one run's"},
};

void print_help() {
  std::printf("usage: spatiallidar <command> [options]   (spatiallidar <command> --help)\n\ncommands:\n");
  for (const auto& c : kCommands) std::printf("  %-17s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const app::UsageError& e) {
      std::fprintf(stderr, "spatiallidar %s: %s (see --help)\n", c.name, e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "spatiallidar %s: error: %s\n", c.name, e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "spatiallidar: unknown command '%s'\n", argv[1]);
  print_help();
  return 2;
}
