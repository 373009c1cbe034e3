#pragma once
//! Subcommands of the srpgnc executable; each returns the process exit code and throws
//! InputError for bad input.
#include <string>

#include "srpgnc/io/input_error.hpp"
#include <vector>

namespace srpgnc::app {

using namespace srpgnc::io;  // the CLI is the I/O layer's front end

int commandVersion(const std::vector<std::string>& args);
int commandEphemeris(const std::vector<std::string>& args);
int commandGravityFromShape(const std::vector<std::string>& args);
int commandRun(const std::vector<std::string>& args);
int commandCampaign(const std::vector<std::string>& args);
int commandValidate(const std::vector<std::string>& args);
int commandPlot(const std::vector<std::string>& args);

}  // namespace srpgnc::app
