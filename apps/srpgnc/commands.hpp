#pragma once
//! Subcommands of the srpgnc executable; each returns the process exit code and throws
//! InputError for bad input.
#include <string>
#include <vector>

namespace srpgnc::app {

int commandVersion(const std::vector<std::string>& args);
int commandEphemeris(const std::vector<std::string>& args);
int commandGravityFromShape(const std::vector<std::string>& args);
int commandRun(const std::vector<std::string>& args);

}  // namespace srpgnc::app
