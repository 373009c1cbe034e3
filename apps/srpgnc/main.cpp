//! srpgnc command-line tool: one executable, one subcommand per job.
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "srpgnc/sim/sim_config.hpp"
#include "srpgnc/io/input_error.hpp"

namespace {

//! An error message on one line whatever it quotes: control characters are shown escaped.
std::string oneLine(const char* message) {
  std::string out;
  for (const char* p = message; *p != '\0'; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

//! One usage line per subcommand (printed by `srpgnc --help` and `srpgnc COMMAND --help`).
struct Usage {
  const char* command;
  const char* synopsis;
  const char* what;
};
constexpr Usage kUsage[] = {
    {"run", "run [SCENARIO.yaml] [--out DIR] [--quiet]", "run a scenario (no file: the embedded paper S2); exit 0/2/3/5/130"},
    {"campaign", "campaign CAMPAIGN.yaml [--out DIR] [--jobs N] [--cases N] [--resume] [--quiet] [--export-case K]",
     "a Monte Carlo campaign (docs/campaigns.md); under mpirun, one case at a time per rank"},
    {"validate", "validate SCENARIO.yaml|CAMPAIGN.yaml", "every check of a run or campaign, nothing simulated; exit 0 or 2"},
    {"plot", "plot DIR", "the plots of a run or campaign folder (the installed plot tools, /usr/bin/python3)"},
    {"ephemeris", "ephemeris --body FILE --epoch EPOCH [--sigma-m2-per-kg S]", "Sun distance, g0 and ACH axes of a body at an epoch"},
    {"gravity-from-shape", "gravity-from-shape SHAPE --degree N --mu MU --ref-radius-m R|auto --out FILE",
     "constant-density spherical harmonics of a shape model"},
    {"version", "version", "the version and the dependency versions (also --version)"},
};

void printUsage(FILE* out) {
  std::fprintf(out, "usage: srpgnc <command> [options]   (srpgnc <command> --help for one command)\ncommands:\n");
  for (const Usage& u : kUsage) std::fprintf(out, "  %s\n      %s\n", u.synopsis, u.what);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "--version") return srpgnc::app::commandVersion({});
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      for (const Usage& u : kUsage) {
        if (command == u.command) {
          std::printf("usage: srpgnc %s\n  %s\n", u.synopsis, u.what);
          return 0;
        }
      }
    }
  }
  try {
    if (command == "version") return srpgnc::app::commandVersion(args);
    if (command == "ephemeris") return srpgnc::app::commandEphemeris(args);
    if (command == "run") return srpgnc::app::commandRun(args);
    if (command == "campaign") return srpgnc::app::commandCampaign(args);
    if (command == "validate") return srpgnc::app::commandValidate(args);
    if (command == "plot") return srpgnc::app::commandPlot(args);
    if (command == "gravity-from-shape") return srpgnc::app::commandGravityFromShape(args);
    if (command == "--help" || command == "-h" || command == "help") {
      printUsage(stdout);
      return 0;
    }
    std::fprintf(stderr, "srpgnc: unknown command '%s' (srpgnc --help lists the commands)\n", oneLine(command.c_str()).c_str());
    return 2;
  } catch (const srpgnc::io::InputError& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "error", oneLine(ex.what()).c_str());
    return 2;
  } catch (const srpgnc::io::OutputError& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "output error", oneLine(ex.what()).c_str());
    return 5;
  } catch (const std::filesystem::filesystem_error& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "output error", oneLine(ex.what()).c_str());
    return 5;
  } catch (const srpgnc::sim::ConfigError& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "error", oneLine(ex.what()).c_str());
    return 2;
  } catch (const srpgnc::sim::NumericalError& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "numerical failure", oneLine(ex.what()).c_str());
    return 3;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "srpgnc: %s: %s\n", "internal error", oneLine(ex.what()).c_str());
    return 4;
  }
}
