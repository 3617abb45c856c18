// model::read_file: the whole file, byte for byte, from a regular file of any size, an empty
// one and a FIFO; a folder or a missing file is a DataError naming the path.
#include "model/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "model/dataset.h"
#include "test_support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

class ReadFileTest : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return dir_.at(name); }
  test_support::TempDir dir_{"input_file"};
};

std::string bytes(size_t n) {
  std::string s(n, '\0');
  for (size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i * 7919) % 256);  // NULs included
  return s;
}

TEST_F(ReadFileTest, ReturnsEveryByteOfRegularFilesOfAnySize) {
  for (size_t n : {size_t(0), size_t(1), size_t(65536), size_t(65537), size_t(700001)}) {
    const std::string want = bytes(n);
    std::ofstream(at("f.bin"), std::ios::binary) << want;
    EXPECT_EQ(model::read_file(at("f.bin")), want) << n;
  }
}

TEST_F(ReadFileTest, ReadsAFifoToItsEnd) {
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  const std::string want = bytes(200000);
  std::thread writer([&] { std::ofstream(at("fifo"), std::ios::binary) << want; });
  const std::string got = model::read_file(at("fifo"));
  writer.join();
  EXPECT_EQ(got, want);
}

TEST_F(ReadFileTest, AFolderOrAMissingFileIsADataErrorNamingThePath) {
  for (const std::string& p : {at(""), at("missing.json")}) {
    try {
      model::read_file(p);
      ADD_FAILURE() << p;
    } catch (const model::DataError& e) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
}

}  // namespace
