#pragma once
// A folder's entries for the window's file browser: folders first, then files, each by name,
// hidden (dot) entries left out. No GUI here, so it is tested on its own.
#include <cstdint>
#include <string>
#include <vector>

namespace tc {

struct FolderEntry {
  std::string name;
  bool folder = false;
  std::uintmax_t bytes = 0;  // files only
};

// `error` gets one line when the folder cannot be read (the list is then empty).
std::vector<FolderEntry> listFolder(const std::string& dir, std::string& error);

// Whether a dropped or chosen file goes to the tubes (.tre, .vtp, .swc) rather than the volume.
bool isTreeFile(const std::string& path);

// "12.3 MB", "512 B": a file size for the list.
std::string sizeText(std::uintmax_t bytes);

}  // namespace tc
