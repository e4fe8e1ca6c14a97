// The output directory of the commands that write into one in place (roll): created with its parents, a
// failure being bad input (FileError naming the path and the cause), never an internal filesystem_error.
#include <filesystem>

#include <bendlab/common/error.hpp>

#include "commands.hpp"

namespace bendlab::app {

void create_output_directory(const std::string& path) {
  if (path.empty()) throw FileError("--out is empty: give the output directory");
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path))
    throw FileError(detail::concat("output directory '", path, "': cannot create it: ",
                                   ec ? ec.message() : "it exists and is not a directory"));
}

}  // namespace bendlab::app
