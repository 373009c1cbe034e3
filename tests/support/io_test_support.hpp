#pragma once
// Helpers shared by the I/O tests: the paper scenarios' folder, the text of the InputError a
// call throws, and a cases.csv without its wall-time column (the one column two runs of the same
// campaign may differ in).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "srpgnc/io/input_error.hpp"
#include "test_support.hpp"

namespace srpgnc::test {

//! scenarios/paper, the folder the paper scenarios' relative paths start from.
inline std::string paperDir() { return (sourceDir() / "scenarios/paper").string(); }

//! what() of the io::InputError `fn` throws, or "(no error)".
template <class Fn>
std::string inputErrorText(Fn&& fn) {
  try {
    fn();
  } catch (const io::InputError& ex) {
    return ex.what();
  }
  return "(no error)";
}

//! The exit code and the merged stdout and stderr of `program` run with `args` (a shell command
//! line), killed after `timeoutS` (a hang: 128 + SIGKILL = 137); runCli runs the srpgnc executable.
struct CliResult {
  int code;
  std::string output;
};
inline CliResult runProgram(const std::string& program, const std::string& args, int timeoutS = 60) {
  const std::string cmd = "timeout -s KILL " + std::to_string(timeoutS) + " " + program + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}
inline CliResult runCli(const std::string& args, int timeoutS = 60) { return runProgram(SRPGNC_CLI, args, timeoutS); }

//! Every subcommand that writes files, with its arguments writing under `dir` and the folder it
//! writes into (a run folder `dir/plotme` must exist for plot).
struct WritingCommand {
  const char* name;
  std::string args;
  std::filesystem::path folder;
};
inline std::vector<WritingCommand> writingCommands(const std::filesystem::path& dir) {
  const std::string campaign = (sourceDir() / "scenarios/campaigns/capture_8mmps.yaml").string();
  const std::string shape = (sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string();
  return {
      {"run", "run --out " + (dir / "run").string() + " --quiet", dir / "run"},
      {"campaign", "campaign " + campaign + " --cases 2 --out " + (dir / "camp").string() + " --quiet", dir / "camp"},
      {"export-case", "campaign " + campaign + " --export-case 1 --out " + (dir / "exp").string(), dir / "exp"},
      {"gravity-from-shape",
       "gravity-from-shape " + shape + " --degree 4 --mu 4 --ref-radius-m auto --out " + (dir / "g" / "f.csv").string(),
       dir / "g"},
      {"plot", "plot " + (dir / "plotme").string(), dir / "plotme"},
  };
}

//! A file's text without its CREATION_DATE line (the wall-clock time a CCSDS file was written).
inline std::string textWithoutCreationDate(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("CREATION_DATE", 0) != 0) out << line << '\n';
  return out.str();
}

//! A fresh folder srpgnc_NAME_PID under the temporary folder (one per test and process).
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("srpgnc_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

//! The whole of a file as bytes ("" when it cannot be read).
inline std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

//! The rows of a cases.csv without its wall_s column (found by name in the header).
inline std::vector<std::string> casesWithoutWall(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  std::size_t wallColumn = 0;
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header) {
      wallColumn = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), "wall_s") - cells.begin());
      header = false;
    }
    if (wallColumn < cells.size()) cells.erase(cells.begin() + static_cast<long>(wallColumn));
    std::string joined;
    for (const std::string& c : cells) joined += c + ",";
    out.push_back(joined);
  }
  return out;
}

}  // namespace srpgnc::test
