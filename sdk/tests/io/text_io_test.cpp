// text_io_test.cpp — bounded reading and checked, atomic writing (rlw/io/text_io.hpp): the size
// and line caps at their exact ends, /dev/zero, directories, /dev/full, replacement whole or not
// at all, permissions and symbolic links kept, no temporary file left behind.
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/io/text_io.hpp"

namespace rlw {
namespace {

std::string freshDirectory(const std::string& name) {
  const std::string dir = testing::TempDir() + "rlw_text_io_" + name + "_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name != "." && name != "..") out.push_back(name);
    }
    ::closedir(d);
  }
  return out;
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReadTextFile, ReadsUpToTheLimitExactlyAndRefusesOneByteMore) {
  const std::string dir = freshDirectory("read");
  const std::string path = dir + "/ten.txt";
  std::ofstream(path, std::ios::binary) << "0123456789";
  const Result<std::string> fits = readTextFile(path, 10, "test file");
  ASSERT_TRUE(fits.ok()) << fits.error().describe();
  EXPECT_EQ(*fits, "0123456789");
  const Result<std::string> over = readTextFile(path, 9, "test file");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(over.error().message(), "test file '" + path + "' is larger than 9 bytes, the most it may be");
  std::remove(path.c_str());
  ::rmdir(dir.c_str());
}

TEST(ReadTextFile, DevZeroStopsAtTheLimitAndADirectorySaysSo) {
  const Result<std::string> zero = readTextFile("/dev/zero", 1 << 20, "seam file");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().kind(), ErrorKind::kInvalidArgument);
  const Result<std::string> dir = readTextFile("/", 1000, "seam file");
  ASSERT_FALSE(dir.ok());
  EXPECT_EQ(dir.error().kind(), ErrorKind::kIo);
  EXPECT_EQ(dir.error().message(), "seam file '/' is a directory; give a file");
  const Result<std::string> missing = readTextFile("/nonexistent/x", 1000, "seam file");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(), "seam file '/nonexistent/x': cannot open it: No such file or directory");
}

TEST(ReadBoundedLine, TakesALineOfExactlyTheLimitAndRefusesOneByteMore) {
  std::istringstream in("abcd\n\nab\r\nabcde\nnever read");
  std::string line;
  Result<bool> r = readBoundedLine(in, line, 4);
  ASSERT_TRUE(r.ok() && *r);
  EXPECT_EQ(line, "abcd");
  r = readBoundedLine(in, line, 4);
  ASSERT_TRUE(r.ok() && *r);
  EXPECT_EQ(line, "");
  r = readBoundedLine(in, line, 4);
  ASSERT_TRUE(r.ok() && *r);
  EXPECT_EQ(line, "ab\r");  // the caller trims
  r = readBoundedLine(in, line, 4);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "a line is longer than 4 bytes, the most a line may be");
  EXPECT_TRUE(line.empty());
}

TEST(ReadBoundedLine, ALastLineWithoutNewlineNulBytesAndTheEnd) {
  std::istringstream in(std::string("a\0b\nlast", 8));
  std::string line;
  ASSERT_TRUE(*readBoundedLine(in, line, 10));
  EXPECT_EQ(line, std::string("a\0b", 3));
  ASSERT_TRUE(*readBoundedLine(in, line, 10));
  EXPECT_EQ(line, "last");
  const Result<bool> end = readBoundedLine(in, line, 10);
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(*end);
  // A line of exactly max + 1 bytes at the very end is refused too.
  std::istringstream five("abcde");
  EXPECT_FALSE(readBoundedLine(five, line, 4).ok());
  // A long run of zero bytes without a newline: refused after max + 1 bytes.
  std::istringstream zeros(std::string(100000, '\0'));
  EXPECT_FALSE(readBoundedLine(zeros, line, 4096).ok());
  EXPECT_LE(static_cast<std::size_t>(zeros.gcount()), 4097U);
}

TEST(WriteTextFile, ReplacesTheFileWholeKeepsItsModeAndLeavesNoTemporaryFile) {
  const std::string dir = freshDirectory("write");
  const std::string path = dir + "/certificate.json";
  ASSERT_TRUE(writeTextFile(path, "old", "the certificate").ok());
  ::chmod(path.c_str(), 0640);
  ASSERT_TRUE(writeTextFile(path, "{\"new\":true}\n", "the certificate").ok());
  EXPECT_EQ(contents(path), "{\"new\":true}\n");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640U);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"certificate.json"});
  std::remove(path.c_str());
  ::rmdir(dir.c_str());
}

TEST(WriteTextFile, FollowsASymbolicLinkAndReplacesItsTarget) {
  const std::string dir = freshDirectory("link");
  const std::string target = dir + "/target.txt";
  const std::string link = dir + "/link.txt";
  ASSERT_TRUE(writeTextFile(target, "old", "the plot").ok());
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  ASSERT_TRUE(writeTextFile(link, "new", "the plot").ok());
  EXPECT_EQ(contents(target), "new");
  struct stat st {};
  ASSERT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  std::remove(link.c_str());
  std::remove(target.c_str());
  ::rmdir(dir.c_str());
}

TEST(WriteTextFile, AFullDeviceFailsNamingTheFileAndStaysADevice) {
  const Status s = writeTextFile("/dev/full", "the certificate", "--json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kIo);
  EXPECT_EQ(s.error().message(), "--json '/dev/full': cannot write it: No space left on device");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // written in place, never renamed over
  EXPECT_TRUE(writeTextFile("/dev/null", "gone", "--json").ok());
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(WriteTextFile, ADirectoryOrAMissingDirectoryFailsAndLeavesNothing) {
  const std::string dir = freshDirectory("refuse");
  const Status onto_directory = writeTextFile(dir, "x", "--svg");
  ASSERT_FALSE(onto_directory.ok());
  EXPECT_EQ(onto_directory.error().message(), "--svg '" + dir + "' is a directory; give a file");
  const Status missing = writeTextFile(dir + "/no/such/dir/plot.svg", "x", "--svg");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind(), ErrorKind::kIo);
  EXPECT_TRUE(entries(dir).empty());
  ::rmdir(dir.c_str());
}

TEST(CheckWritable, SaysWhatIsWrongBeforeAnyWork) {
  EXPECT_TRUE(checkWritable(testing::TempDir() + "rlw_not_yet_there.csv", "--csv").ok());
  EXPECT_EQ(checkWritable("/", "--csv").error().message(), "--csv '/' is a directory; give a file");
  EXPECT_EQ(checkWritable("/nonexistent/dir/x.csv", "--csv").error().message(),
            "--csv '/nonexistent/dir/x.csv': cannot write it: its directory '/nonexistent/dir' does not exist");
  EXPECT_TRUE(checkWritable("/dev/null", "--csv").ok());
  EXPECT_EQ(checkReadable("/", "--seam-file").error().message(), "--seam-file '/' is a directory; give a file");
  EXPECT_EQ(checkReadable("", "--seam-file").error().message(), "--seam-file: the file name is empty");
}

TEST(SameFile, ByIdentityOrByNormalisedPath) {
  EXPECT_TRUE(sameFile("/dev/null", "/dev/../dev/null"));
  EXPECT_TRUE(sameFile("/tmp/rlw_none/a.svg", "/tmp/rlw_none/./b/../a.svg"));
  EXPECT_FALSE(sameFile("/tmp/rlw_none/a.svg", "/tmp/rlw_none/b.svg"));
  EXPECT_TRUE(isSpecialFile("/dev/null"));
  EXPECT_FALSE(isSpecialFile("/"));
}

}  // namespace
}  // namespace rlw
