#include "app/studio/file_browser.h"

#include <algorithm>
#include <filesystem>

namespace app {

namespace fs = std::filesystem;

FolderListing list_folder(const std::string& folder, const std::vector<std::string>& suffixes, bool with_files) {
  FolderListing out;
  std::error_code ec;
  const fs::path abs = fs::absolute(folder.empty() ? "." : folder, ec).lexically_normal();
  out.folder = abs.string();
  if (out.folder.size() > 1 && out.folder.back() == '/') out.folder.pop_back();
  fs::directory_iterator it(abs, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = out.folder + ": " + ec.message();
    return out;
  }
  std::vector<FolderEntry> folders, files;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) {
      out.error = out.folder + ": " + ec.message();
      break;
    }
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) {
      folders.push_back({name, true, 0});
      continue;
    }
    if (!with_files || !it->is_regular_file(e2)) continue;
    const bool wanted = suffixes.empty() || std::any_of(suffixes.begin(), suffixes.end(), [&](const std::string& s) {
                          return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
                        });
    if (wanted) files.push_back({name, false, static_cast<uint64_t>(it->file_size(e2))});
  }
  auto by_name = [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  out.entries = std::move(folders);
  out.entries.insert(out.entries.end(), files.begin(), files.end());
  return out;
}

std::string browse_start(const std::string& path) {
  std::error_code ec;
  if (!path.empty()) {
    if (fs::is_directory(path, ec)) return fs::absolute(path, ec).lexically_normal().string();
    const fs::path parent = fs::absolute(path, ec).parent_path();
    if (!parent.empty() && fs::is_directory(parent, ec)) return parent.lexically_normal().string();
  }
  return fs::current_path(ec).string();
}

}  // namespace app
