//! `srpgnc validate FILE` and `srpgnc plot DIR`.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "commands.hpp"
#include "data_dir.hpp"
#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/io/yaml_reader.hpp"

namespace srpgnc::app {

int commandValidate(const std::string& file) {
  // A document with `cases` or `base` is a campaign (loadCampaign names the other key when it
  // is missing); anything else is read as a scenario. Every check a run or a campaign makes is
  // made (files read, frozen orbits designed, every component configured, case 0 of a campaign
  // built); nothing is simulated.
  YamlMap doc = YamlMap::loadFile(file);
  if (doc.has("cases") || doc.has("base")) {
    const CampaignSpec spec = loadCampaign(file);
    std::printf("%s: valid campaign '%s' (%ld cases of %s)\n", file.c_str(), spec.name.c_str(), spec.cases,
                spec.baseFile.c_str());
  } else {
    const Scenario sc = loadScenario(file);
    std::printf("%s: valid scenario '%s' (%.3f d)\n", file.c_str(), sc.name.c_str(), sc.config.duration / 86400.0);
  }
  return 0;
}

int commandPlot(const std::string& dirName) {
  namespace fs = std::filesystem;
  const fs::path dir = dirName;
  std::string tool;
  if (fs::is_regular_file(dir / "cases.csv")) {
    tool = "plot_campaign.py";
  } else if (fs::is_regular_file(dir / "trajectory.csv")) {
    tool = "plot_run.py";
  } else {
    throw InputError(dir.string() + ": neither a run folder (trajectory.csv) nor a campaign folder (cases.csv)");
  }
  const OutputFolderLock lock(dir.string());  // no run or campaign writes into it meanwhile
  const std::string script = (fs::path(dataDir()) / "tools" / tool).string();
  // Debian's interpreter has matplotlib (python3-matplotlib); another python3 first on PATH may not.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const pid_t pid = fork();
  if (pid == 0) {
    execlp(python.c_str(), python.c_str(), script.c_str(), dir.c_str(), static_cast<char*>(nullptr));
    std::perror("srpgnc: cannot start python3");
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  // Exit 2: the tool refused the folder's files (its one-line message is above): bad input.
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2)
    throw InputError(dir.string() + ": " + tool + " cannot plot these files (its message above)");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw OutputError(dir.string() + ": " + tool + " failed (exit " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "; it needs python3-matplotlib)");
  }
  return 0;
}

}  // namespace srpgnc::app
