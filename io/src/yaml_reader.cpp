#include "srpgnc/io/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"
#include "srpgnc/sim/number_text.hpp"

namespace srpgnc::io {

namespace {

std::string markText(const YAML::Mark& mark) {
  if (mark.is_null()) return "";
  return std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ":";
}

std::string scalarText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return "'" + sim::echoText(node.Scalar()) + "'";
  if (node.IsSequence()) return "(a list)";
  return "(a map)";
}

}  // namespace

bool Range::contains(double v) const {
  const bool aboveLo = loOpen ? v > lo : v >= lo;
  const bool belowHi = hiOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Range::describe() const {
  if (std::isinf(hi) && std::isinf(lo)) return "any finite number";
  if (std::isinf(hi)) return std::string(loOpen ? "> " : ">= ") + sim::numberText(lo);
  if (std::isinf(lo)) return std::string(hiOpen ? "< " : "<= ") + sim::numberText(hi);
  return std::string(loOpen ? "in (" : "in [") + sim::numberText(lo) + ", " + sim::numberText(hi) +
         (hiOpen ? ")" : "]");
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

namespace {

//! Line:column of byte `pos` in `text` (1-based).
std::string positionOf(const std::string& text, std::size_t pos) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < pos && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column) + ":";
}

//! The first byte that is not part of well-formed UTF-8 (overlong forms, surrogates and code
//! points above U+10FFFF included), or npos.
std::size_t firstInvalidUtf8(const std::string& text) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  for (std::size_t k = 0; k < text.size();) {
    const unsigned char c = byte(k);
    std::size_t n = 0;
    unsigned long cp = 0;
    if (c < 0x80) {
      ++k;
      continue;
    }
    if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
      cp = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      cp = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      cp = c & 0x07u;
    } else {
      return k;
    }
    if (k + n >= text.size()) return k;  // truncated sequence
    for (std::size_t j = 1; j <= n; ++j) {
      if ((byte(k + j) & 0xC0u) != 0x80u) return k;
      cp = (cp << 6) | (byte(k + j) & 0x3Fu);
    }
    const unsigned long minimum = n == 1 ? 0x80 : n == 2 ? 0x800 : 0x10000;
    if (cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return k;
    k += n + 1;
  }
  return std::string::npos;
}

//! Duplicate keys (yaml-cpp keeps both and answers with the first) and non-scalar keys, anywhere.
void checkKeys(const YAML::Node& node, const std::string& name, int depth) {
  if (depth > kMaxYamlDepth)
    throw InputError(name + ":" + markText(node.Mark()) + " nested deeper than " + std::to_string(kMaxYamlDepth) +
                     " levels");
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) {
        throw InputError(name + ":" + markText(entry.first.Mark()) +
                         " a key must be a plain name, not a list or a map");
      }
      const std::string key = entry.first.Scalar();
      if (!seen.insert(key).second) {
        throw InputError(name + ":" + markText(entry.first.Mark()) + " duplicate key '" + key +
                         "' (each key may appear once)");
      }
      checkKeys(entry.second, name, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) checkKeys(item, name, depth + 1);
  }
}

//! One pass over the document's events before any node is built: refuses the first anchor or
//! alias (an alias repeats a subtree without copying it, and nine nested anchors of nine aliases
//! are 9^9 nodes to any reader that walks the tree: "billion laughs"), and lists or maps nested
//! deeper than kMaxYamlDepth, block or flow alike (yaml-cpp recurses once per level: the bound
//! keeps a hostile file from exhausting the stack, and is met long before yaml-cpp's own guard).
class CheckEvents final : public YAML::EventHandler {
 public:
  explicit CheckEvents(const std::string& name) : name_(name) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { check(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw InputError(name_ + ":" + markText(mark) +
                     " a YAML alias ('*'): anchors and aliases are not accepted; write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    check(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void check(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor) {
      throw InputError(name_ + ":" + markText(mark) +
                       " a YAML anchor ('&'): anchors and aliases are not accepted; write the value out");
    }
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    check(mark, anchor);
    if (++depth_ > kMaxYamlDepth) {
      throw InputError(name_ + ":" + markText(mark) + " lists or maps nested deeper than " +
                       std::to_string(kMaxYamlDepth) + " levels");
    }
  }
  const std::string& name_;
  int depth_ = 0;
};

}  // namespace

YamlMap YamlMap::loadString(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes) {
    throw InputError(name + ": " + std::to_string(text.size()) + " bytes, more than a scenario file may hold (" +
                     std::to_string(kMaxYamlBytes) + ")");
  }
  if (const std::size_t bad = firstInvalidUtf8(text); bad != std::string::npos) {
    throw InputError(name + ":" + positionOf(text, bad) + " invalid UTF-8 (byte 0x" + [&] {
      char hex[3];
      std::snprintf(hex, sizeof hex, "%02X", static_cast<unsigned>(static_cast<unsigned char>(text[bad])));
      return std::string(hex);
    }() + ")");
  }
  std::vector<YAML::Node> documents;
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    CheckEvents check(name);
    while (parser.HandleNextDocument(check)) {
    }
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& ex) {
    throw InputError(name + ":" + markText(ex.mark) + " YAML syntax error: " + ex.msg);
  }
  if (documents.size() > 1) {
    throw InputError(name + ":" + markText(documents[1].Mark()) +
                     " a second YAML document ('---'): one document per file");
  }
  if (documents.empty() || !documents[0].IsMap()) throw InputError(name + ": the document must be a YAML map of keys");
  checkKeys(documents[0], name, 0);
  return YamlMap(documents[0], name, "");
}

YamlMap YamlMap::loadFile(const std::string& file) { return loadString(readInputFile(file, kMaxYamlBytes), file); }

std::string YamlMap::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

std::string YamlMap::where(const std::string& key) const {
  const YAML::Node child = node_[key];
  const YAML::Mark mark = child.IsDefined() ? child.Mark() : node_.Mark();
  return file_ + ":" + markText(mark) + " key '" + keyPath(key) + "'";
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  const std::string detail = "value " + scalarText(node_[key]) + " " + what;
  throw InputError(where(key) + ": " + detail, keyPath(key), detail);
}

std::string positionOfKey(const YAML::Node& root, const std::string& keyPath) {
  // Node::reset rebinds; operator= would write one node's content into the other (yaml-cpp).
  YAML::Node current;
  current.reset(root);
  for (std::size_t start = 0;;) {
    const std::size_t dot = keyPath.find('.', start);
    const std::string key = keyPath.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!current.IsMap()) return "";
    bool found = false;
    for (const auto& entry : current) {
      if (entry.first.IsScalar() && entry.first.Scalar() == key) {
        current.reset(entry.second);
        found = true;
        break;
      }
    }
    if (!found) return "";
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return markText(current.Mark());
}

YAML::Node YamlMap::lookup(const std::string& key, bool required) {
  known_.insert(key);
  const YAML::Node child = node_[key];
  if (required && (!child.IsDefined() || child.IsNull())) {
    std::string message = file_ + ":" + markText(node_.Mark()) + " missing required key '" + keyPath(key) + "'";
    for (const auto& entry : node_) {  // a near miss is most likely a typo of this key
      const std::string other = entry.first.as<std::string>();
      if (other != key && editDistance(other, key) <= std::max<std::size_t>(2, key.size() / 4)) {
        message += "; found unknown key '" + keyPath(other) + "' at line " +
                   std::to_string(entry.first.Mark().line + 1) + " (a typo?)";
        break;
      }
    }
    throw InputError(message);
  }
  return child;
}

bool YamlMap::has(const std::string& key) {
  known_.insert(key);
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

double YamlMap::requireDouble(const std::string& key, const Range& range) {
  const YAML::Node child = lookup(key, true);
  double v = 0.0;
  if (!child.IsScalar()) fail(key, "is not a number");
  try {
    v = child.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "is not a number");
  }
  if (!std::isfinite(v)) fail(key, "is not finite");
  if (!range.contains(v)) fail(key, "must be " + range.describe());
  return v;
}

double YamlMap::optionalDouble(const std::string& key, double fallback, const Range& range) {
  return has(key) ? requireDouble(key, range) : fallback;
}

int YamlMap::requireInt(const std::string& key, int lo, int hi) {
  const YAML::Node child = lookup(key, true);
  long v = 0;
  if (!child.IsScalar()) fail(key, "is not an integer");
  try {
    v = child.as<long>();
  } catch (const YAML::Exception&) {
    fail(key, "is not an integer");
  }
  if (v < lo || v > hi) fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

std::uint64_t YamlMap::optionalUint64(const std::string& key, std::uint64_t fallback) {
  if (!has(key)) return fallback;
  const YAML::Node child = lookup(key, true);
  if (!child.IsScalar()) fail(key, "is not an integer");
  // Digits only, read as a 64-bit integer: a fraction (7.9), an exponent, a sign or a value
  // past 2^64 - 1 is an error, never a truncation.
  const std::string& text = child.Scalar();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || text.front() == '+' || ec != std::errc() || end != text.data() + text.size()) {
    fail(key, "is not an integer in [0, 18446744073709551615]");
  }
  return v;
}

int YamlMap::optionalInt(const std::string& key, int fallback, int lo, int hi) {
  return has(key) ? requireInt(key, lo, hi) : fallback;
}

bool YamlMap::optionalBool(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node child = node_[key];
  if (!child.IsScalar()) fail(key, "is not true/false");
  try {
    return child.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "is not true/false");
  }
}

std::string YamlMap::requireString(const std::string& key) {
  const YAML::Node child = lookup(key, true);
  if (!child.IsScalar()) fail(key, "is not a string");
  return child.Scalar();
}

std::string YamlMap::optionalString(const std::string& key, const std::string& fallback) {
  return has(key) ? requireString(key) : fallback;
}

std::string YamlMap::requireChoice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string v = requireString(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    fail(key, "must be one of: " + list);
  }
  return v;
}

std::string YamlMap::optionalChoice(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& choices) {
  return has(key) ? requireChoice(key, choices) : fallback;
}

std::vector<double> YamlMap::requireVector(const std::string& key, std::size_t n, const Range& range) {
  const YAML::Node child = lookup(key, true);
  if (!child.IsSequence() || child.size() != n) fail(key, "must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (std::size_t k = 0; k < n; ++k) {
    double v = 0.0;
    try {
      v = child[k].as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a list of " + std::to_string(n) + " numbers (entry " + std::to_string(k) + ")");
    }
    if (!std::isfinite(v) || !range.contains(v)) {
      fail(key, "entry " + std::to_string(k) + " must be " + range.describe());
    }
    out.push_back(v);
  }
  return out;
}

YamlMap YamlMap::requireMap(const std::string& key) {
  const YAML::Node child = lookup(key, true);
  if (!child.IsMap()) fail(key, "must be a map of keys");
  return YamlMap(child, file_, keyPath(key));
}

std::optional<YamlMap> YamlMap::optionalMap(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return requireMap(key);
}

std::vector<YamlMap> YamlMap::optionalMapList(const std::string& key) {
  std::vector<YamlMap> out;
  if (!has(key)) return out;
  const YAML::Node child = lookup(key, true);
  if (!child.IsSequence() || child.size() == 0) fail(key, "must be a non-empty list of maps");
  for (std::size_t k = 0; k < child.size(); ++k) {
    if (!child[k].IsMap()) fail(key, "item " + std::to_string(k) + " is not a map of keys");
    out.push_back(YamlMap(child[k], file_, keyPath(key) + "[" + std::to_string(k) + "]"));
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (known_.count(key) != 0) continue;
    std::string best;
    std::size_t bestDistance = 0;
    for (const std::string& k : known_) {
      const std::size_t dist = editDistance(key, k);
      if (best.empty() || dist < bestDistance) {
        best = k;
        bestDistance = dist;
      }
    }
    std::string message = file_ + ":" + markText(entry.first.Mark()) + " unknown key '" + keyPath(key) + "'";
    if (!best.empty()) message += "; did you mean '" + keyPath(best) + "'?";
    throw InputError(message);
  }
}

}  // namespace srpgnc::io
