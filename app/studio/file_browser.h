// The Open panel's file browser, as data: the entries of one folder (folders first, then the
// files a path field takes), so the panel only draws what list_folder() returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace app {

struct FolderEntry {
  std::string name;
  bool is_folder = false;
  uint64_t bytes = 0;  // files only
};

struct FolderListing {
  std::string folder;  // absolute, normalised
  std::vector<FolderEntry> entries;
  std::string error;   // why the folder could not be read ("" = it could)
};

// The folders and (with_files) the files whose name ends in one of `suffixes` (all files when
// empty) of `folder`, each group sorted by name; hidden entries (".name") are left out. A
// missing or unreadable folder gives an empty listing with `error` set, never an exception.
FolderListing list_folder(const std::string& folder, const std::vector<std::string>& suffixes, bool with_files = true);

// The folder to start browsing from for a path field holding `path`: the path itself when it
// is a folder, else its parent when that exists, else the current folder.
std::string browse_start(const std::string& path);

}  // namespace app
