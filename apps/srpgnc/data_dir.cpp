#include "data_dir.hpp"

#include <cstdlib>
#include <filesystem>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::app {

std::string dataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SRPGNC_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!fs::is_directory(fs::path(env) / "scenarios")) {
      throw io::InputError(std::string("SRPGNC_DATA_DIR=") + env + ": no scenarios/ folder there");
    }
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "srpgnc";
    if (fs::is_directory(installed / "scenarios")) return installed.string();
    // Still in the build tree it was built in: the source tree.
    if (fs::equivalent(exe.parent_path(), fs::path(SRPGNC_BUILD_BIN_DIR), ec) &&
        fs::is_directory(fs::path(SRPGNC_SOURCE_TREE) / "scenarios")) {
      return SRPGNC_SOURCE_TREE;
    }
  }
  throw io::InputError("cannot find srpgnc's data folder (scenarios/, data/): install srpgnc, or set SRPGNC_DATA_DIR");
}

}  // namespace srpgnc::app
