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

void printUsage() {
  std::fprintf(stderr,
               "usage: srpgnc <command> [options]\n"
               "commands:\n"
               "  version                      print the version and the dependency versions\n"
               "  ephemeris --body FILE --epoch EPOCH [--sigma-m2-per-kg S]\n"
               "                               Sun distance, g0 and ACH axes of a body at an epoch\n"
               "  run [SCENARIO.yaml] [--out DIR] [--quiet]\n"
               "                               run a scenario (default: the paper's Q-law stationkeeping, S2)\n"
               "  campaign CAMPAIGN.yaml [--out DIR] [--jobs N] [--cases N] [--resume] [--quiet] [--export-case K]\n"
               "                               a Monte Carlo campaign of a scenario (docs/campaigns.md)\n"
               "  gravity-from-shape SHAPE --degree N --mu MU --ref-radius-m R|auto --out FILE\n"
               "                               constant-density spherical harmonics of a shape model\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage();
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "version") return srpgnc::app::commandVersion(args);
    if (command == "ephemeris") return srpgnc::app::commandEphemeris(args);
    if (command == "run") return srpgnc::app::commandRun(args);
    if (command == "campaign") return srpgnc::app::commandCampaign(args);
    if (command == "gravity-from-shape") return srpgnc::app::commandGravityFromShape(args);
    if (command == "--help" || command == "-h" || command == "help") {
      printUsage();
      return 0;
    }
    std::fprintf(stderr, "srpgnc: unknown command '%s'\n", oneLine(command.c_str()).c_str());
    printUsage();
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
