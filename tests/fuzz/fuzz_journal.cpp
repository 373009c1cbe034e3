// libFuzzer entry point for the campaign journal reader (--resume): any bytes as the journal of
// the shipped capture campaign must give rows whose checksums hold (or none) or an InputError
// naming what changed, never a crash, a hang or a sanitizer report; every row it keeps must
// parse as a row of the campaign. Built with clang when SRPGNC_FUZZERS=ON.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "srpgnc/io/campaign.hpp"
#include "srpgnc/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const srpgnc::io::CampaignSpec spec =
      srpgnc::io::loadCampaign(std::string(SRPGNC_PAPER_DIR) + "/../campaigns/capture_8mmps.yaml");
  static const std::string path = "/tmp/srpgnc_fuzz_journal_" + std::to_string(getpid()) + ".csv";
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    std::vector<std::string> damaged;
    for (const auto& [k, row] : srpgnc::io::readJournal(path, spec, damaged)) {
      long parsed = -1;
      if (!srpgnc::io::parseCaseRow(row, srpgnc::io::drawColumns(spec).size(), parsed) || parsed != k) std::abort();
    }
  } catch (const srpgnc::io::InputError&) {
  }
  return 0;
}
