#include "io/line_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"

namespace vesicle {
namespace {

using ::testing::HasSubstr;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("vesicle_line_reader_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LineReader, SkipsBlankAndCommentLinesAndCountsLines) {
  const std::string path = write_temp("a.txt", "# header\n\n  1 2.5  -3e2 # tail\r\n\t+4 nan\n");
  LineReader in(path, '#');
  ASSERT_TRUE(in.next());
  EXPECT_EQ(in.line_number(), 3);
  EXPECT_EQ(in.line(), "1 2.5  -3e2");
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in.integer(0, "i"), 1);
  EXPECT_EQ(in.real(1, "x"), 2.5);
  EXPECT_EQ(in.real(2, "y"), -300.0);
  ASSERT_TRUE(in.next());
  EXPECT_EQ(in.line_number(), 4);
  EXPECT_EQ(in.integer(0, "i"), 4);
  EXPECT_TRUE(std::isnan(in.real(1, "x")));
  EXPECT_THAT(error_of([&] { in.coordinate(1, "x of vertex 9"); }),
              HasSubstr(":4: non-finite coordinate 'nan' for x of vertex 9"));
  EXPECT_FALSE(in.next());
  EXPECT_THAT(error_of([&] { in.expect_line("face 7"); }),
              HasSubstr(":4: unexpected end of file (truncated?): expected face 7"));
}

TEST(LineReader, MalformedNumbersNameFileLineAndToken) {
  const std::string path = write_temp("b.txt", "1.5x 2 3.0\n");
  LineReader in(path);
  ASSERT_TRUE(in.next());
  EXPECT_THAT(error_of([&] { in.real(0, "x of vertex 0"); }),
              HasSubstr(path + ":1: malformed number '1.5x' for x of vertex 0"));
  EXPECT_THAT(error_of([&] { in.integer(2, "a vertex index"); }),
              HasSubstr(path + ":1: malformed integer '3.0' for a vertex index"));
  EXPECT_THAT(error_of([&] { in.expect_tokens(4, "numbers for node 1"); }),
              HasSubstr(path + ":1: expected 4 numbers for node 1, got 3"));
  EXPECT_THAT(error_of([&] { in.real(5, "z of vertex 0"); }),
              HasSubstr(":1: missing z of vertex 0"));
}

TEST(LineReader, MissingFileAndDirectory) {
  EXPECT_EQ(error_of([] { LineReader in("/nonexistent/x.off"); }),
            "cannot open mesh file '/nonexistent/x.off': No such file or directory");
  EXPECT_THAT(error_of([] { LineReader in(std::filesystem::temp_directory_path().string()); }),
              HasSubstr("Is a directory"));
}

}  // namespace
}  // namespace vesicle
