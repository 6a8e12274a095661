// Tests of io/csv_writer and io/atomic_file: exact round trip of numbers, row-length checks,
// rows on disk right after write_row, and atomic writes that leave either the old file or the
// complete new one, and never a temporary file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"

#include "temporary_folder.hpp"

namespace vesicle {
namespace {

namespace fs = std::filesystem;

class CsvFolder : public testing::TemporaryFolderTest {};
using testing::read_file;


std::string thrown_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "<nothing thrown>";
}

/// Header and rows of a CSV file of numbers (every cell parsed with strtod).
struct ParsedCsv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> texts;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  return cells;
}

ParsedCsv parse_csv(const std::string& text) {
  ParsedCsv csv;
  EXPECT_TRUE(!text.empty() && text.back() == '\n') << "last line not terminated";
  std::stringstream stream(text);
  std::string line;
  std::getline(stream, line);
  csv.columns = split(line);
  while (std::getline(stream, line)) {
    csv.texts.push_back(split(line));
    std::vector<double> row;
    for (const std::string& cell : csv.texts.back()) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      EXPECT_EQ(*end, '\0') << "not a number: " << cell;
    }
    csv.rows.push_back(row);
  }
  return csv;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class CsvWriterTest : public CsvFolder {};

TEST_F(CsvWriterTest, StreamedRowsRoundTripExactly) {
  const fs::path path = folder_ / "diagnostics.csv";
  const std::vector<double> awkward = {0.1,
                                       1.0 / 3.0,
                                       -0.0,
                                       1e-300,
                                       std::numeric_limits<double>::denorm_min(),
                                       std::numeric_limits<double>::max(),
                                       -2.5e17,
                                       std::numeric_limits<double>::infinity()};
  {
    CsvWriter csv(path, {"step", "time", "energy"});
    EXPECT_EQ(read_file(path), "step,time,energy\n");
    for (std::size_t k = 0; k < awkward.size(); ++k) {
      csv.write_row({static_cast<long>(k), awkward[k], -awkward[k]});
      // On disk right away, before the writer is closed.
      EXPECT_EQ(parse_csv(read_file(path)).rows.size(), k + 1);
    }
    csv.write_row(std::vector<double>{1e6, std::nan(""), 7.0});
    const std::vector<CsvValue> ints = {INT_MAX, -1, std::int64_t{1} << 60};
    csv.write_row(ints);
  }
  const ParsedCsv read = parse_csv(read_file(path));
  EXPECT_EQ(read.columns, (std::vector<std::string>{"step", "time", "energy"}));
  ASSERT_EQ(read.rows.size(), awkward.size() + 2);
  for (std::size_t k = 0; k < awkward.size(); ++k) {
    EXPECT_EQ(read.texts[k][0], std::to_string(k));  // integers written as integers
    EXPECT_TRUE(same_bits(read.rows[k][1], awkward[k])) << read.texts[k][1];
    EXPECT_TRUE(same_bits(read.rows[k][2], -awkward[k])) << read.texts[k][2];
  }
  EXPECT_EQ(read.texts[0][1], "0.1");  // shortest round-trip text, not 0.10000000000000001
  EXPECT_EQ(read.texts[awkward.size()][0], "1000000");
  EXPECT_TRUE(std::isnan(read.rows[awkward.size()][1]));
  EXPECT_EQ(read.texts.back(),
            (std::vector<std::string>{"2147483647", "-1", "1152921504606846976"}));
}

TEST_F(CsvWriterTest, WrongColumnCountThrowsAndWritesNothing) {
  const fs::path path = folder_ / "table.csv";
  CsvWriter csv(path, {"a", "b", "c"});
  csv.write_row({1, 2, 3});
  const std::string message = thrown_message([&] { csv.write_row({1.0, 2.0}); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("CSV row has 2 values, expected 3"), std::string::npos) << message;
  EXPECT_NE(thrown_message([&] { csv.write_row(std::vector<double>(4, 0.0)); })
                .find("has 4 values, expected 3"),
            std::string::npos);
  EXPECT_EQ(read_file(path), "a,b,c\n1,2,3\n");
  csv.write_row({4, 5, 6});  // still usable
  EXPECT_EQ(read_file(path), "a,b,c\n1,2,3\n4,5,6\n");
}

TEST_F(CsvWriterTest, RejectsBadColumnNames) {
  EXPECT_NE(thrown_message([&] { CsvWriter(folder_ / "x.csv", {"a", "a"}); })
                .find("column 'a' appears twice"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { CsvWriter(folder_ / "x.csv", {"a,b"}); })
                .find("'a,b' contains ','"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { CsvWriter(folder_ / "x.csv", {"a", ""}); })
                .find("empty CSV column name"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { CsvWriter(folder_ / "x.csv", {}); }).find("at least one column"),
            std::string::npos);
  EXPECT_TRUE(files().empty());  // names are checked before the file is created
}

TEST_F(CsvWriterTest, CannotCreateNamesThePath) {
  const fs::path path = folder_ / "no" / "such" / "folder" / "x.csv";
  const std::string message = thrown_message([&] { CsvWriter(path, {"a"}); });
  EXPECT_NE(message.find("cannot create '" + path.string() + "': No such file or directory"),
            std::string::npos)
      << message;
}

TEST_F(CsvWriterTest, DiskFullNamesThePath) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  const std::string message = thrown_message([&] { CsvWriter("/dev/full", {"a", "b"}); });
  EXPECT_NE(message.find("cannot write '/dev/full': No space left on device"), std::string::npos)
      << message;
}

TEST_F(CsvWriterTest, WholeTableIsWrittenAtomically) {
  const fs::path path = folder_ / "table.csv";
  const std::vector<std::string> columns = {"x", "y"};
  write_csv_table(path, columns, {{1, 0.5}, {2, 0.25}});
  EXPECT_EQ(read_file(path), "x,y\n1,0.5\n2,0.25\n");

  Eigen::MatrixXd values(3, 2);
  values << 0.1, 0.2, 1.0 / 3.0, -1e-20, 4.0, 5.0;
  write_csv_matrix(path, columns, values);
  const ParsedCsv read = parse_csv(read_file(path));
  ASSERT_EQ(read.rows.size(), 3u);
  for (Eigen::Index i = 0; i < 3; ++i) {
    for (Eigen::Index j = 0; j < 2; ++j) EXPECT_TRUE(same_bits(read.rows[i][j], values(i, j)));
  }
  EXPECT_EQ(files(), std::vector<std::string>{"table.csv"});

  // A bad row is found before anything is written: the old table stays, no temporary file.
  const std::string before = read_file(path);
  const std::string message =
      thrown_message([&] { write_csv_table(path, columns, {{1, 2}, {3}}); });
  EXPECT_NE(message.find(path.string() + ": CSV row has 1 values, expected 2"),
            std::string::npos)
      << message;
  EXPECT_NE(thrown_message([&] { write_csv_matrix(path, columns, Eigen::MatrixXd::Zero(2, 3)); })
                .find("CSV matrix has 3 columns of values, expected 2"),
            std::string::npos);
  EXPECT_EQ(read_file(path), before);
  EXPECT_EQ(files(), std::vector<std::string>{"table.csv"});
}

TEST_F(CsvWriterTest, TableIntoMissingFolderNamesThePathAndCreatesNothing) {
  const fs::path path = folder_ / "missing" / "table.csv";
  const std::string message = thrown_message([&] { write_csv_table(path, {"a"}, {{1.0}}); });
  EXPECT_NE(message.find("cannot create '" + path.string() + "': No such file or directory"),
            std::string::npos)
      << message;
  EXPECT_TRUE(files().empty());
}

// A restart keeps the rows up to its checkpoint, drops later and incomplete ones, appends.
TEST_F(CsvWriterTest, ReopenKeepsTheFirstRowsAndAppends) {
  const fs::path path = folder_ / "d.csv";
  {
    CsvWriter w(path, {"step", "E"});
    for (int n = 0; n < 5; ++n) w.write_row({n, 0.5 * n});
  }
  std::ofstream(path, std::ios::app) << "5,2.";  // a row cut off by a kill
  {
    CsvWriter w = CsvWriter::reopen(path, {"step", "E"}, 3);
    w.write_row({3, 9.0});
  }
  EXPECT_EQ(read_file(path), "step,E\n0,0\n1,0.5\n2,1\n3,9\n");
  EXPECT_EQ(files(), std::vector<std::string>{"d.csv"});
}

TEST_F(CsvWriterTest, ReopenRefusesOtherColumnsAndTooFewRows) {
  const fs::path path = folder_ / "d.csv";
  {
    CsvWriter w(path, {"step", "E"});
    w.write_row({0, 1.0});
  }
  try {
    CsvWriter::reopen(path, {"step", "F"}, 1);
    FAIL() << "other columns accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("d.csv' line 1: the columns differ"), std::string::npos)
        << e.what();
  }
  try {
    CsvWriter::reopen(path, {"step", "E"}, 2);
    FAIL() << "missing rows accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 complete rows, the restart needs 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(path), "step,E\n0,1\n");  // untouched by the refusals
}

class AtomicFileTest : public CsvFolder {};

TEST_F(AtomicFileTest, NothingVisibleBeforeCommit) {
  const fs::path path = folder_ / "result.txt";
  write_file_atomically(path, "old\n");
  {
    AtomicFileWriter writer(path);
    EXPECT_EQ(writer.temporary_path(),
              fs::path(path.string() + ".tmp." + std::to_string(::getpid())));
    writer.write("new ");
    writer.write("contents\n");
    EXPECT_EQ(read_file(path), "old\n");
    writer.commit();
    EXPECT_EQ(read_file(path), "new contents\n");
    EXPECT_THROW(writer.write("more"), Error);
    EXPECT_THROW(writer.commit(), Error);
  }
  EXPECT_EQ(files(), std::vector<std::string>{"result.txt"});
}

TEST_F(AtomicFileTest, AbandonedWriteKeepsTheOldFileAndRemovesTheTemporary) {
  const fs::path path = folder_ / "result.txt";
  write_file_atomically(path, "old\n");
  try {
    AtomicFileWriter writer(path);
    writer.write("half of a new fi");
    EXPECT_EQ(files().size(), 2u);  // result.txt and its temporary
    throw std::runtime_error("simulated failure while producing the contents");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file(path), "old\n");
  EXPECT_EQ(files(), std::vector<std::string>{"result.txt"});
}

/// Simulates a disk that fills up mid-file: the file size limit makes write(2) fail (EFBIG).
TEST_F(AtomicFileTest, WriteFailureKeepsTheOldFileAndNamesThePath) {
  const fs::path path = folder_ / "big.bin";
  write_file_atomically(path, "old\n");

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string message;
  {
    const std::string contents(4 << 20, 'x');
    message = thrown_message([&] { write_file_atomically(path, contents); });
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);

  EXPECT_NE(message.find("cannot write '" + path.string() + "': File too large"),
            std::string::npos)
      << message;
  EXPECT_EQ(read_file(path), "old\n");
  EXPECT_EQ(files(), std::vector<std::string>{"big.bin"});
}

TEST_F(AtomicFileTest, MissingFolderNamesThePath) {
  const fs::path path = folder_ / "missing" / "x.txt";
  const std::string message = thrown_message([&] { write_file_atomically(path, "x"); });
  EXPECT_NE(message.find("cannot create '" + path.string() + "': No such file or directory"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(".tmp."), std::string::npos) << message;
}

}  // namespace
}  // namespace vesicle
