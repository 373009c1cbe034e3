#pragma once
//! Calendar epochs "YYYY-MM-DDTHH:MM:SS[.sss] TDB" (the only time scale srpgnc uses).
#include <string>

#include "srpgnc/time/epoch.hpp"

namespace srpgnc::io {

//! Parse an epoch string; throws InputError naming `context` (file and key) on any defect.
[[nodiscard]] time::Epoch parseEpoch(const std::string& text, const std::string& context);

//! "2025-01-01T00:00:00.000 TDB"
[[nodiscard]] std::string formatEpoch(time::Epoch epoch);

}  // namespace srpgnc::io
