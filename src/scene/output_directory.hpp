#pragma once
/// \file
/// The output directory of a run, written like a database transaction: every file goes into a fresh temporary
/// directory beside it (`.NAME.tmp-PID-N/` in the same parent, hence on the same filesystem), which is renamed
/// into place only when the run ends. So a failed, interrupted, crashed or concurrent run never leaves a
/// directory that mixes two runs' files, and never destroys the previous result:
///  - commit(): the run converged; the directory replaces DIR atomically (renameat2 RENAME_EXCHANGE, then the
///    old content is deleted), and the stale DIR.failed/ and DIR.interrupted/ of earlier runs are removed;
///  - keep(".failed") / keep(".interrupted"): the run did not converge, failed or was stopped; its own last
///    good state goes to DIR.failed/ or DIR.interrupted/ (replacing an older one there) and DIR is untouched;
///  - a process killed outright leaves only its `.NAME.tmp-PID-N/` beside DIR.
/// Every filesystem problem is a FileError naming the path and the cause (bad input: exit code 2).

#include <string>

namespace bendlab {

class OutputDirectory {
 public:
  /// Checks `directory` (not empty, not an existing non-directory, parent creatable and writable) and creates
  /// the temporary directory. Throws FileError naming the path and the cause.
  explicit OutputDirectory(const std::string& directory);
  /// A directory neither committed nor kept (an exception escaped) is kept as DIR.failed/.
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The temporary directory to write into, with a trailing '/'.
  const std::string& path() const { return temporary_slash_; }
  /// The final directory, DIR as given (normalised, no trailing '/').
  const std::string& target() const { return target_; }

  /// Moves the temporary directory to DIR (replacing it). Returns DIR.
  std::string commit();
  /// Moves the temporary directory to DIR + suffix (replacing it); DIR is untouched. Returns that path.
  std::string keep(const std::string& suffix);

 private:
  void place(const std::string& destination);
  std::string target_, parent_, temporary_, temporary_slash_;
  bool done_ = false;
};

/// Writes `text` to `path`, checking the open, the write and the close (a full disk shows at the flush).
/// Throws FileError naming the path and the cause.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace bendlab
