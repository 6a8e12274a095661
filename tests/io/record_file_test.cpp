// The checkpoint container: exact round trip, and every kind of damage is rejected by name.
#include "io/record_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.hpp"
#include "temporary_folder.hpp"

namespace vesicle {
namespace {

using testing::read_file;

class RecordFileTest : public testing::TemporaryFolderTest {
 protected:
  std::filesystem::path path() const { return folder_ / "state.vckp"; }
  void write_sample() const {
    RecordFile f;
    f.set_text("config", "eps = 0.02\ntau = 0.001\n");
    Eigen::MatrixXd x(3, 2);
    x << 1.0 / 3.0, -0.0, 1e-300, std::numeric_limits<double>::denorm_min(), 5, -7.25;
    f.set_reals("x", x);
    f.set_integers("step", {123456789012345LL});
    f.set_reals("empty", Eigen::MatrixXd(0, 1));
    f.write(path());
  }
  void overwrite(const std::string& bytes) const {
    std::ofstream(path(), std::ios::binary | std::ios::trunc) << bytes;
  }
  std::string read_error() const {
    try {
      RecordFile::read(path());
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(RecordFileTest, RoundTripIsBitwise) {
  write_sample();
  const RecordFile f = RecordFile::read(path());
  EXPECT_EQ(f.text("config"), "eps = 0.02\ntau = 0.001\n");
  const Eigen::MatrixXd x = f.reals("x", 3, 2);
  EXPECT_EQ(x(0, 0), 1.0 / 3.0);
  EXPECT_TRUE(std::signbit(x(0, 1)));
  EXPECT_EQ(x(1, 1), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(x(2, 1), -7.25);
  EXPECT_EQ(f.integer("step"), 123456789012345LL);
  EXPECT_EQ(f.reals("empty").size(), 0);
  EXPECT_EQ(files(), std::vector<std::string>{"state.vckp"});  // no temporary left
}

TEST_F(RecordFileTest, MissingRecordWrongKindAndWrongShapeNameTheRecord) {
  write_sample();
  const RecordFile f = RecordFile::read(path());
  EXPECT_THROW(
      {
        try {
          f.text("nodes");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("has no record 'nodes'"), std::string::npos);
          throw;
        }
      },
      Error);
  EXPECT_THROW(f.text("x"), Error);
  EXPECT_THROW(f.reals("x", 2, 3), Error);
  EXPECT_THROW(f.integer("x"), Error);
}

TEST_F(RecordFileTest, EveryFlippedByteIsDetected) {
  write_sample();
  const std::string good = read_file(path());
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    overwrite(bad);
    EXPECT_FALSE(read_error().empty()) << "byte " << i << " flipped was accepted";
  }
}

TEST_F(RecordFileTest, TruncatedPaddedAndForeignFilesAreRejectedWithReason) {
  write_sample();
  const std::string good = read_file(path());
  overwrite(good.substr(0, good.size() / 2));
  EXPECT_NE(read_error().find("truncated"), std::string::npos) << read_error();
  overwrite(good + "x");
  EXPECT_NE(read_error().find("truncated or padded"), std::string::npos) << read_error();
  overwrite("step,t\n0,0\n");
  EXPECT_NE(read_error().find("is not a vesicle checkpoint"), std::string::npos) << read_error();
  std::string other_version = good;
  other_version[8] = 9;
  overwrite(other_version);
  EXPECT_NE(read_error().find("format version 9"), std::string::npos) << read_error();
  std::filesystem::remove(path());
  EXPECT_NE(read_error().find("cannot open checkpoint"), std::string::npos) << read_error();
}

}  // namespace
}  // namespace vesicle
