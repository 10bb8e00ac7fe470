#include "file_listing.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

namespace tc {

std::vector<FolderEntry> listFolder(const std::string& dir, std::string& error) {
  namespace fs = std::filesystem;
  std::vector<FolderEntry> out;
  error.clear();
  std::error_code ec;
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error = dir + ": " + ec.message();
    return out;
  }
  for (const fs::directory_entry& e : it) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    FolderEntry f;
    f.name = name;
    f.folder = e.is_directory(ec);
    if (!f.folder) f.bytes = e.file_size(ec);
    if (ec) f.bytes = 0, ec.clear();
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const FolderEntry& a, const FolderEntry& b) {
    if (a.folder != b.folder) return a.folder;
    return a.name < b.name;
  });
  return out;
}

bool isTreeFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".tre" || ext == ".vtp" || ext == ".swc";
}

std::string sizeText(std::uintmax_t bytes) {
  char text[32];
  const double b = static_cast<double>(bytes);
  if (b < 1024) std::snprintf(text, sizeof text, "%.0f B", b);
  else if (b < 1024.0 * 1024) std::snprintf(text, sizeof text, "%.1f kB", b / 1024);
  else if (b < 1024.0 * 1024 * 1024) std::snprintf(text, sizeof text, "%.1f MB", b / (1024.0 * 1024));
  else std::snprintf(text, sizeof text, "%.2f GB", b / (1024.0 * 1024 * 1024));
  return text;
}

}  // namespace tc
