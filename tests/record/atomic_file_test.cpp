#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vesselsim/record/atomic_file.hpp"
#include "vesselsim/record/streamed_file.hpp"

namespace vesselsim::record {
namespace {

TEST(AtomicFile, ReplacesTheTargetWholeAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "vesselsim_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.txt").string();
  record::WriteFileAtomically(path, "first");
  record::WriteFileAtomically(path, "second");
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(record::WriteFileAtomically((dir / "missing" / "x.txt").string(), "x"), std::runtime_error);
}


// A full device (/dev/full: every write fails with ENOSPC) is an error naming the file and the cause,
// at the write or at the close, never a silent short file (issue #11).
TEST(StreamedFile, AFullDiskIsAWriteErrorWithItsCause) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  StreamedFile file("/dev/full");
  try {
    file.Append("t_s\n0\n");
    file.Close();
    FAIL() << "no error from /dev/full";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.path(), "/dev/full");
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
}

TEST(StreamedFile, WritesLargeAndSmallAppendsInOrder) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "vesselsim_streamed.txt";
  std::string expected;
  {
    StreamedFile file(path.string());
    for (int i = 0; i < 3; ++i) {
      const std::string big(StreamedFile::kBlock + 7, static_cast<char>('a' + i));
      file.Append("row\n");
      file.Append(big);
      expected += "row\n" + big;
    }
    file.Close();
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), expected);
}

}  // namespace
}  // namespace vesselsim::record
