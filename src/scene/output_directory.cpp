#include <bendlab/scene/output_directory.hpp>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace fs = std::filesystem;

namespace {
// renameat2's flag (linux/fs.h), spelled here so that no kernel header is needed.
constexpr unsigned kRenameExchange = 1u << 1;

std::string in_quotes(const fs::path& p) { return "'" + p.string() + "'"; }

// Swaps `from` and `to` atomically (both must exist); false when the filesystem cannot (EINVAL, ENOSYS).
bool exchange(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), kRenameExchange) == 0) return true;
  if (errno == EINVAL || errno == ENOSYS) return false;
  throw FileError(detail::concat("cannot move the run's directory ", in_quotes(from), " to ", in_quotes(to), ": ",
                                 std::strerror(errno)));
}
}  // namespace

OutputDirectory::OutputDirectory(const std::string& directory) {
  if (directory.empty()) throw FileError("--out is empty: give the output directory (created or replaced)");
  fs::path p = fs::path(directory).lexically_normal();
  if (p.has_filename() == false && p.has_parent_path()) p = p.parent_path();  // "out/" -> "out"
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == ".." || p == p.root_path())
    throw FileError(detail::concat("output directory ", in_quotes(directory),
                                   ": name a directory to create or replace, not '.', '..' or '/'"));
  target_ = p.string();
  parent_ = p.has_parent_path() ? p.parent_path().string() : ".";
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw FileError(detail::concat("output directory ", in_quotes(target_),
                                   " exists and is not a directory; remove it or choose another --out"));
  fs::create_directories(parent_, ec);
  if (ec || !fs::is_directory(parent_))
    throw FileError(detail::concat("output directory ", in_quotes(target_), ": cannot create its parent ",
                                   in_quotes(parent_), ": ", ec ? ec.message() : "not a directory"));
  static std::atomic<int> counter{0};
  for (int attempt = 0;; ++attempt) {
    temporary_ = (fs::path(parent_) / detail::concat(".", name, ".tmp-", ::getpid(), "-", counter++)).string();
    if (fs::create_directory(temporary_, ec)) break;
    if (ec || attempt > 100)
      throw FileError(detail::concat("output directory ", in_quotes(target_), ": cannot create a directory in ",
                                     in_quotes(parent_), " to write the run into: ",
                                     ec ? ec.message() : "name collision"));
  }
  temporary_slash_ = (fs::path(temporary_) / "").string();
}

OutputDirectory::~OutputDirectory() {
  if (done_) return;
  try {
    keep(".failed");
  } catch (...) {  // a destructor must not throw; the temporary directory then stays where it is
  }
}

void OutputDirectory::place(const std::string& destination) {
  std::error_code ec;
  if (std::rename(temporary_.c_str(), destination.c_str()) == 0) {
    done_ = true;
    return;
  }
  if (errno != EEXIST && errno != ENOTEMPTY && errno != EISDIR && errno != ENOTDIR)
    throw FileError(detail::concat("cannot move the run's directory ", in_quotes(temporary_), " to ",
                                   in_quotes(destination), ": ", std::strerror(errno)));
  // The destination exists (an earlier run): swap, then delete the old content now at the temporary name.
  if (!exchange(temporary_, destination)) {
    // No atomic exchange on this filesystem: two renames, the old result moved aside first (never deleted
    // before the new one is in place).
    const std::string aside = temporary_ + ".old";
    if (std::rename(destination.c_str(), aside.c_str()) != 0 ||
        std::rename(temporary_.c_str(), destination.c_str()) != 0)
      throw FileError(detail::concat("cannot move the run's directory ", in_quotes(temporary_), " to ",
                                     in_quotes(destination), ": ", std::strerror(errno)));
    fs::remove_all(aside, ec);
  } else {
    fs::remove_all(temporary_, ec);
  }
  done_ = true;
}

std::string OutputDirectory::commit() {
  place(target_);
  std::error_code ec;
  for (const char* stale : {".failed", ".interrupted"}) fs::remove_all(target_ + stale, ec);
  return target_;
}

std::string OutputDirectory::keep(const std::string& suffix) {
  place(target_ + suffix);
  return target_ + suffix;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FileError(detail::concat(in_quotes(path), ": cannot open for writing: ", std::strerror(errno)));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw FileError(detail::concat(in_quotes(path), ": write failed: ", std::strerror(errno)));
}

}  // namespace bendlab
