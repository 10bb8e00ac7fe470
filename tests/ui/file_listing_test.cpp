// The file browser's listing: folders first, then files, by name, hidden entries left out; an
// unreadable folder is one line.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "ui/file_listing.h"

namespace tc {
namespace {

namespace fs = std::filesystem;

TEST(FileListing, FoldersFirstThenFilesByName) {
  const fs::path dir = fs::temp_directory_path() / ("tubecast-listing-" + std::to_string(::getpid()));
  fs::create_directories(dir / "series");
  fs::create_directories(dir / "a-folder");
  std::ofstream(dir / "tree.tre") << "x";
  std::ofstream(dir / "b.mha") << "xyz";
  std::ofstream(dir / ".hidden") << "";
  std::string error;
  const std::vector<FolderEntry> e = listFolder(dir.string(), error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "a-folder");
  EXPECT_TRUE(e[0].folder);
  EXPECT_EQ(e[1].name, "series");
  EXPECT_EQ(e[2].name, "b.mha");
  EXPECT_EQ(e[2].bytes, 3u);
  EXPECT_EQ(e[3].name, "tree.tre");
  EXPECT_TRUE(listFolder((dir / "missing").string(), error).empty());
  EXPECT_NE(error.find("missing"), std::string::npos);
  fs::remove_all(dir);
}

TEST(FileListing, TreesAndSizes) {
  EXPECT_TRUE(isTreeFile("a/b.TRE"));
  EXPECT_TRUE(isTreeFile("x.vtp"));
  EXPECT_TRUE(isTreeFile("x.swc"));
  EXPECT_FALSE(isTreeFile("x.mha"));
  EXPECT_FALSE(isTreeFile("dicom-folder"));
  EXPECT_EQ(sizeText(512), "512 B");
  EXPECT_EQ(sizeText(1536), "1.5 kB");
  EXPECT_EQ(sizeText(3u * 1024 * 1024), "3.0 MB");
}

}  // namespace
}  // namespace tc
