#pragma once
//! Subcommands of the srpgnc executable. main.cpp parses the command line (CLI11) into these
//! option structs; each command returns the process exit code and throws InputError for bad
//! input that only the command can see (a file, a value that depends on a file).
#include <optional>
#include <string>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::app {

using namespace srpgnc::io;  // the CLI is the I/O layer's front end

struct RunOptions {
  std::optional<std::string> scenario;  //!< none: the embedded paper S2 (an empty path is an error)
  std::string outDir;                   //!< empty: runs/<scenario name>
  bool quiet = false;
};

struct CampaignOptions {
  std::string campaign;
  std::string outDir;  //!< empty: runs/<campaign name>
  std::optional<int> jobs;
  std::optional<int> cases;
  std::optional<int> exportCase;
  bool resume = false;
  bool quiet = false;
};

struct EphemerisOptions {
  std::string body;
  std::string epoch;
  double sigma_m2PerKg = 1.0 / 74.0;
};

struct GravityFromShapeOptions {
  std::string shape;
  int degree = 0;
  double mu_m3PerS2 = 0.0;
  std::string refRadius;  //!< metres, or "auto"
  std::string out;
};

int commandVersion();
int commandEphemeris(const EphemerisOptions& o);
int commandGravityFromShape(const GravityFromShapeOptions& o);
int commandRun(const RunOptions& o);
int commandCampaign(const CampaignOptions& o);
int commandValidate(const std::string& file);
int commandPlot(const std::string& dir);

}  // namespace srpgnc::app
