#pragma once
//! The one way srpgnc writes JSON (summary.json, campaign.json): nlohmann::ordered_json (keys in
//! the documented order), two-space indent, doubles in their shortest round-trip form, invalid
//! UTF-8 (never expected: the readers reject it) replaced by U+FFFD rather than thrown after a
//! run. Non-finite numbers must not reach a document: JSON has none; callers use nullptr where
//! the schema (docs/schema/) allows null.
#include <nlohmann/json.hpp>
#include <string>

namespace srpgnc::io {

using Json = nlohmann::ordered_json;

inline std::string dumpJson(const Json& doc) { return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

}  // namespace srpgnc::io
