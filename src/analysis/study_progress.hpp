#pragma once
// What an interrupted convergence study needs besides its reference run's checkpoint: the
// reference's area at t = 0 and error maxima so far, and every comparison made up to the
// checkpoint (docs/checkpoints.md, "Convergence studies"). The compared levels are not saved:
// they are short by construction (tau ~ h^3) and run again, to the same bits for the same
// threads.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/convergence_study.hpp"
#include "time/checkpoint.hpp"

namespace vesicle {

struct StudyProgress {
  Index step = 0;           ///< the reference step of the checkpoint this belongs to
  Real area0 = 0;           ///< reference area after initialize()
  Real e_A = 0, e_div = 0;  ///< reference maxima over its steps so far
  /// per compared level (coarsest first), the comparisons at reference steps <= step
  std::vector<std::vector<ErrorsAtTime>> history;
};

/// `directory/checkpoints/study_<step>.vrec`, the companion of checkpoint_<step>.vckp.
std::filesystem::path study_progress_path(const std::filesystem::path& directory, Index step);

/// Writes the progress file atomically, then removes progress files whose checkpoint is gone.
void write_study_progress(const std::filesystem::path& directory, const StudyProgress& progress);
/// Reads and verifies a progress file of `n_levels` compared levels; throws vesicle::Error
/// naming the file and the defect.
StudyProgress read_study_progress(const std::filesystem::path& path, std::size_t n_levels);

struct StudyResumePoint {
  Checkpoint checkpoint;
  StudyProgress progress;
};
/// The newest checkpoint of `directory` that reads back intact together with its progress
/// file; a damaged newer pair is reported through `warn` and skipped. Throws vesicle::Error
/// naming the folder if there is none.
StudyResumePoint newest_study_resume_point(const std::filesystem::path& directory,
                                           std::size_t n_levels,
                                           const std::function<void(const std::string&)>& warn);

}  // namespace vesicle
