#include "analysis/study_progress.hpp"

#include <gtest/gtest.h>

#include <fmt/core.h>

#include <fstream>

#include "common/error.hpp"
#include "temporary_folder.hpp"

namespace vesicle {
namespace {

namespace fs = std::filesystem;

class StudyProgressTest : public testing::TemporaryFolderTest {
 protected:
  static StudyProgress sample(Index step) {
    StudyProgress p;
    p.step = step;
    p.area0 = 4 * 3.14159265358979 + 1e-13;
    p.e_A = 1.6031e-10;
    p.e_div = 1.0 / 3.0;
    p.history = {{{0, 0.1, 0.2, 0.3, 0.4}, {0.004, 1e-300, 2.5e-4, 7.0 / 3.0, 1e-17}},
                 {},
                 {{0.0005, 1, 2, 3, 4}}};
    return p;
  }
  /// A stand-in for the checkpoint a progress file belongs to (kept only beside one).
  void touch_checkpoint(Index step) const {
    std::filesystem::create_directories(folder_ / "checkpoints");
    std::ofstream(folder_ / "checkpoints" / fmt::format("checkpoint_{:06d}.vckp", step)) << "x";
  }
};

TEST_F(StudyProgressTest, ReadsBackBitwise) {
  touch_checkpoint(48);
  const StudyProgress p = sample(48);
  write_study_progress(folder_, p);
  const StudyProgress q = read_study_progress(study_progress_path(folder_, 48), 3);
  EXPECT_EQ(q.step, 48);
  EXPECT_EQ(q.area0, p.area0);
  EXPECT_EQ(q.e_A, p.e_A);
  EXPECT_EQ(q.e_div, p.e_div);
  ASSERT_EQ(q.history.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(q.history[i].size(), p.history[i].size()) << "level " << i;
    for (std::size_t k = 0; k < p.history[i].size(); ++k) {
      const ErrorsAtTime &a = p.history[i][k], &b = q.history[i][k];
      EXPECT_EQ(a.t, b.t);
      EXPECT_EQ(a.e_X, b.e_X);
      EXPECT_EQ(a.e_u, b.e_u);
      EXPECT_EQ(a.e_phi, b.e_phi);
      EXPECT_EQ(a.e_E, b.e_E);
    }
  }
}

TEST_F(StudyProgressTest, OtherLevelCountIsAnErrorNamingTheFile) {
  touch_checkpoint(8);
  write_study_progress(folder_, sample(8));
  const fs::path path = study_progress_path(folder_, 8);
  try {
    read_study_progress(path, 2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + "' holds 3 compared levels, the study has 2"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(StudyProgressTest, KeepsOnlyTheFilesOfExistingCheckpoints) {
  touch_checkpoint(8);
  touch_checkpoint(16);
  write_study_progress(folder_, sample(4));  // its checkpoint is gone: removed at once
  write_study_progress(folder_, sample(8));
  write_study_progress(folder_, sample(16));
  EXPECT_FALSE(fs::exists(study_progress_path(folder_, 4)));
  EXPECT_TRUE(fs::exists(study_progress_path(folder_, 8)));
  EXPECT_TRUE(fs::exists(study_progress_path(folder_, 16)));
}

TEST_F(StudyProgressTest, NoCheckpointIsAnErrorNamingTheFolder) {
  try {
    newest_study_resume_point(folder_, 1, [](const std::string&) {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot continue the study in '" + folder_.string() +
                                         "': it holds no checkpoints"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vesicle
