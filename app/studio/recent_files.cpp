#include "app/studio/recent_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "model/output_file.h"

namespace app {

namespace fs = std::filesystem;

const char* recent_kind_name(RecentKind k) {
  switch (k) {
    case RecentKind::dataroot: return "dataroot";
    case RecentKind::qa: return "qa";
    case RecentKind::checkpoint: return "checkpoint";
    case RecentKind::traces: return "traces";
  }
  return "?";
}

void RecentFiles::touch(RecentKind kind, const std::string& path) {
  if (path.empty()) return;
  auto& list = paths[static_cast<int>(kind)];
  list.erase(std::remove(list.begin(), list.end(), path), list.end());
  list.insert(list.begin(), path);
  if (list.size() > kMaxPerKind) list.resize(kMaxPerKind);
}

std::string recent_files_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  fs::path base;
  if (xdg && *xdg) {
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    base = fs::path(home && *home ? home : ".") / ".config";
  }
  return (base / "spatiallidar-studio" / "recent.json").string();
}

RecentFiles load_recent_files(const std::string& path, std::string* warning) {
  RecentFiles r;
  std::ifstream in(path);
  if (!in) return r;
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    if (warning) *warning = path + ": not a JSON object; recent files start empty";
    return r;
  }
  for (int k = 0; k < kNumRecentKinds; ++k) {
    auto it = j.find(recent_kind_name(static_cast<RecentKind>(k)));
    if (it == j.end() || !it->is_array()) continue;
    for (const auto& p : *it)
      if (p.is_string() && r.paths[k].size() < RecentFiles::kMaxPerKind) r.paths[k].push_back(p.get<std::string>());
  }
  return r;
}

void save_recent_files(const std::string& path, const RecentFiles& recent) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < kNumRecentKinds; ++k) j[recent_kind_name(static_cast<RecentKind>(k))] = recent.paths[k];
  fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  model::write_output(path, j.dump(2) + "\n");
}

}  // namespace app
