#include "analysis/study_progress.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "common/error.hpp"
#include "io/record_file.hpp"

namespace vesicle {

namespace fs = std::filesystem;

namespace {

constexpr Eigen::Index history_columns = 6;  // level index, t, e_X, e_u, e_phi, e_E

}  // namespace

fs::path study_progress_path(const fs::path& directory, Index step) {
  return directory / "checkpoints" / fmt::format("study_{:06d}.vrec", step);
}

void write_study_progress(const fs::path& directory, const StudyProgress& progress) {
  Index rows = 0;
  for (const auto& level : progress.history) rows += static_cast<Index>(level.size());
  Eigen::MatrixXd history(rows, history_columns);
  Index r = 0;
  for (std::size_t i = 0; i < progress.history.size(); ++i) {
    for (const ErrorsAtTime& a : progress.history[i]) {
      history.row(r++) << static_cast<Real>(i), a.t, a.e_X, a.e_u, a.e_phi, a.e_E;
    }
  }
  RecordFile file;
  file.set_integers("step", {progress.step});
  file.set_integers("levels", {static_cast<std::int64_t>(progress.history.size())});
  file.set_reals("area0", Eigen::MatrixXd::Constant(1, 1, progress.area0));
  file.set_reals("e_A", Eigen::MatrixXd::Constant(1, 1, progress.e_A));
  file.set_reals("e_div", Eigen::MatrixXd::Constant(1, 1, progress.e_div));
  file.set_reals("history", history);
  file.write(study_progress_path(directory, progress.step));

  // A progress file is of use only beside its checkpoint (CheckpointWriter keeps the newest).
  std::vector<fs::path> keep;
  for (const fs::path& checkpoint : list_checkpoints(directory)) {
    const std::string stem = checkpoint.stem().string();  // checkpoint_<step>
    keep.push_back(checkpoint.parent_path() / ("study_" + stem.substr(stem.find('_') + 1) + ".vrec"));
  }
  for (const fs::directory_entry& e : fs::directory_iterator(directory / "checkpoints")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("study_", 0) != 0 || e.path().extension() != ".vrec") continue;
    if (std::find(keep.begin(), keep.end(), e.path()) == keep.end()) {
      std::error_code ec;
      fs::remove(e.path(), ec);  // left behind, it costs only disk space
    }
  }
}

StudyProgress read_study_progress(const fs::path& path, std::size_t n_levels) {
  const RecordFile file = RecordFile::read(path);
  VESICLE_CHECK(file.integer("levels") == static_cast<std::int64_t>(n_levels),
                "study progress '" << path.string() << "' holds " << file.integer("levels")
                                   << " compared levels, the study has " << n_levels);
  StudyProgress p;
  p.step = static_cast<Index>(file.integer("step"));
  p.area0 = file.real("area0");
  p.e_A = file.real("e_A");
  p.e_div = file.real("e_div");
  const Eigen::MatrixXd history = file.reals("history", -1, history_columns);
  p.history.resize(n_levels);
  for (Eigen::Index r = 0; r < history.rows(); ++r) {
    const auto i = static_cast<std::size_t>(history(r, 0));
    VESICLE_CHECK(history(r, 0) == static_cast<Real>(i) && i < n_levels,
                  "study progress '" << path.string() << "': history row " << r
                                     << " names level index " << history(r, 0));
    p.history[i].push_back({history(r, 1), history(r, 2), history(r, 3), history(r, 4),
                            history(r, 5)});
  }
  return p;
}

StudyResumePoint newest_study_resume_point(const fs::path& directory, std::size_t n_levels,
                                           const std::function<void(const std::string&)>& warn) {
  const std::vector<fs::path> checkpoints = list_checkpoints(directory);
  VESICLE_CHECK(!checkpoints.empty(), "cannot continue the study in '"
                                          << directory.string()
                                          << "': it holds no checkpoints/checkpoint_*.vckp");
  std::string problems;
  for (const fs::path& path : checkpoints) {
    try {
      StudyResumePoint point;
      point.checkpoint = read_checkpoint(path);
      const fs::path progress = study_progress_path(directory, point.checkpoint.state.step);
      VESICLE_CHECK(fs::exists(progress), "'" << progress.string() << "' is missing");
      point.progress = read_study_progress(progress, n_levels);
      VESICLE_CHECK(point.progress.step == point.checkpoint.state.step,
                    "'" << progress.string() << "' is of step " << point.progress.step);
      return point;
    } catch (const Error& e) {
      warn(fmt::format("{}; trying an older checkpoint", e.what()));
      problems += problems.empty() ? e.what() : std::string("; ") + e.what();
    }
  }
  VESICLE_THROW("cannot continue the study in '" << directory.string()
                                                 << "': no valid checkpoint (" << problems << ")");
}

}  // namespace vesicle
