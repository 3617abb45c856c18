// `spatiallidar serve`: the project's own model behind the backend protocol (docs/backend.md),
// JSON lines on stdin and stdout, so a client talks to it exactly as to a user's Python model.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/backend_protocol.h"
#include "model/dataset.h"
#include "model/net/inference.h"

namespace app {

namespace {

void reply(const std::string& line) {
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

std::vector<OptionDef> serve_options() {
  return joined(dataset_option_defs(opt::dataroot.with_help("dataset root a request's lidar_path is read under")),
                {opt::checkpoint});
}

}  // namespace

int cmd_serve(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar serve [options]\n"
         "Answers backend-protocol requests (docs/backend.md: hello, encode, answer) read as JSON lines\n"
         "from stdin, one reply line each on stdout, until stdin closes. A sample is found by its\n"
         "lidar_path under --dataroot, or comes with its points inline.\n",
         serve_options());
  if (a.answered_help()) return 0;
  auto session = model::InferenceSession::load(a.get("checkpoint", model::default_checkpoint_path()));
  std::string dataroot;
  std::string dataset = "nuscenes";
  if (a.has("dataroot")) {
    const model::LoadOptions lo = dataset_options(a);
    dataroot = lo.dataroot;
    dataset = lo.format == model::DataFormat::kitti ? "kitti" : "nuscenes";
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string id = "null";
    try {
      const model::BackendRequest r = model::parse_backend_request(line, &id);
      if (r.op == "hello") {
        reply(model::backend_ok(r.id, "\"name\":" + model::json_quote(session.model_name()) + ",\"variant\":" +
                                          model::json_quote(model::variant_name(session.variant())) + ",\"protocol\":" +
                                          std::to_string(model::kBackendProtocol)));
        continue;
      }
      if (!session.has_scene() || session.encoded_sample_token() != r.sample.token || r.op == "encode") {
        model::Scene sc;
        sc.sample_token = r.sample.token;
        sc.dataset = dataset;
        if (r.sample.inline_points) {
          sc.points = r.sample.points;
        } else {
          if (dataroot.empty()) throw std::runtime_error("sample.lidar_path: needs serve --dataroot (or send points)");
          if (r.sample.lidar_path.find("..") != std::string::npos)
            throw std::runtime_error("sample.lidar_path: a path inside the dataroot, got '" + r.sample.lidar_path + "'");
          sc.scan_path = dataroot + "/" + r.sample.lidar_path;
          model::load_points(sc);
        }
        session.encode(sc);
      }
      if (r.op == "encode") {
        reply(model::backend_ok(r.id, ""));
        continue;
      }
      const model::Trace tr = session.answer(r.question, r.qa_id);
      reply(model::backend_ok(r.id, "\"trace\":" + model::trace_to_json_line(tr)));
    } catch (const std::exception& e) {
      reply(model::backend_error(id, e.what()));
    }
  }
  return 0;
}

}  // namespace app
