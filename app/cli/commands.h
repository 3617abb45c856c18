// The `spatiallidar` subcommands. Each lives in its own cmd_<name>.cpp, takes the
// arguments after its name, and returns the process exit code. Errors are thrown
// (UsageError, DataError, std::runtime_error) and turned into one stderr line by main.
#pragma once

namespace app {

int cmd_sim(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_qa(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_export_vtp(int argc, char** argv);
int cmd_pretrain_encoder(int argc, char** argv);
int cmd_train(int argc, char** argv);
int cmd_eval(int argc, char** argv);
int cmd_ask(int argc, char** argv);
int cmd_check_traces(int argc, char** argv);
int cmd_score(int argc, char** argv);
int cmd_serve(int argc, char** argv);
int cmd_realism(int argc, char** argv);
int cmd_merge_reports(int argc, char** argv);

}  // namespace app
