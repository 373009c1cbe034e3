#pragma once
//! Calendar epochs "YYYY-MM-DDTHH:MM:SS[.sss] TDB" (the only time scale srpgnc uses).
#include <string>

#include "srpgnc/time/epoch.hpp"

namespace srpgnc::io {

//! Parse an epoch string; throws InputError naming `context` (file and key) on any defect.
[[nodiscard]] time::Epoch parseEpoch(const std::string& text, const std::string& context);

//! "2025-01-01T00:00:00.000 TDB" (to the nearest millisecond)
[[nodiscard]] std::string formatEpoch(time::Epoch epoch);

//! Append "2025-01-01T00:00:00.000" (formatEpoch without the time scale) to `out`: the CCSDS
//! ASCII time code A, written digit by digit (no printf: one per row of the OEM and AEM files).
void appendCcsdsTime(std::string& out, time::Epoch epoch);

}  // namespace srpgnc::io
