// Deterministic mutation fuzzing of everything a user hands the CLI, in eight families: the
// paper scenarios, the body file, the coefficient file, a mesh, a campaign file, a campaign
// journal (resumed: exit 0 must give the uninterrupted cases.csv), YAML anchors and aliases
// and special files (a FIFO, /dev/zero, a directory, a symlink loop: exit 2 only), the first
// four mutated 1-3 times by line- and byte-level
// operators (interesting numbers, deleted, duplicated and swapped lines, stray bytes, truncation,
// typos, second documents, deep nesting). Every mutant is run through the real executable and
// must end in one of: exit 0 with finite outputs and a complete summary; exit 2 with one line
// "srpgnc: error: ..." naming one of the case's files; exit 3 with a recorded numerical event.
// Never a signal, a timeout, an internal error or a sanitizer report. `validate` of each run
// mutant must agree with the run: exit 2 when the run exits 2, exit 0 otherwise.
// usage: srpgnc_fuzz_inputs --cli PATH --source DIR [--mutants N] [--first K] [--seed S] [--jobs J] [--keep DIR]
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "srpgnc/io/campaign.hpp"

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}
std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

const char* kInteresting[] = {"0",      "-1",          "1",          "1e308",       "-1e308",
                              "5e-324", "1e-308",      ".nan",       "nan",         ".inf",
                              "-.inf",  "inf",         "2147483648", "-2147483649", "9223372036854775808",
                              "\"\"",   "x",           "1e6",        "-0.0",        "16.5",
                              "[1, 2]", "{a: 1}",      "~",          "true",        "0x10",
                              "1e999",  "00000000001", "3.0e",       "''"};

//! One mutation of the text.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> lines = splitLines(text);
  if (lines.empty()) lines.push_back("");
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % (n == 0 ? 1 : n)); };
  const std::size_t i = pick(lines.size());
  std::string& line = lines[i];
  switch (rng() % 12) {
    case 0:
    case 1:
    case 2: {  // replace a number (or the value after ':' / ',') by an interesting one
      std::size_t start = std::string::npos;
      for (std::size_t k = 0; k < line.size(); ++k) {
        if ((std::isdigit(static_cast<unsigned char>(line[k])) != 0) &&
            (k == 0 || std::strchr(" :,[=", line[k - 1]) != nullptr)) {
          if (start == std::string::npos || pick(3) == 0) start = k;
        }
      }
      if (start != std::string::npos) {
        std::size_t end = start;
        while (end < line.size() && std::strchr("0123456789.eE+-", line[end]) != nullptr) ++end;
        line.replace(start, end - start, kInteresting[pick(std::size(kInteresting))]);
      } else {
        line += std::string(" ") + kInteresting[pick(std::size(kInteresting))];
      }
      break;
    }
    case 3:
      lines.erase(lines.begin() + static_cast<long>(i));
      break;
    case 4:
      lines.insert(lines.begin() + static_cast<long>(i), line);
      break;
    case 5:
      std::swap(line, lines[pick(lines.size())]);
      break;
    case 6: {  // stray bytes
      const char bytes[] = {'\v', '\f', '\0', '\t', '\r', '\xff', '\xc0', ':', '-',
                            '#',  '"',  '\'', '[',  '{',  '&',    '*',    '!'};
      line.insert(pick(line.size() + 1), 1, bytes[pick(sizeof bytes)]);
      break;
    }
    case 7: {  // truncate the file
      std::string all = joinLines(lines);
      return all.substr(0, pick(all.size() + 1));
    }
    case 8:  // a typo in a key
      if (!line.empty()) line[pick(line.size())] = static_cast<char>('a' + pick(26));
      break;
    case 9:
      lines.insert(lines.begin() + static_cast<long>(i),
                   pick(2) == 0 ? "---" : line.substr(0, line.find(':') + 1) + " 7");
      break;
    case 10:
      line += " " + std::string(pick(200) + 1, '[');
      break;
    case 11:
      line = std::string(pick(6), ' ') + line;
      break;  // indentation
  }
  return joinLines(lines);
}

struct Outcome {
  enum Kind { kOk, kInputError, kNumerical, kFailure } kind = kFailure;
  std::string detail;
};

//! Run argv with stdout discarded and stderr to a file, killed after `timeout`.
int runProcess(const std::vector<std::string>& argv, const fs::path& errFile, double timeout, bool& timedOut) {
  timedOut = false;
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    const int err = open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(devnull, 1);
    dup2(err, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      timedOut = true;
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return status;
}

Outcome classify(int status, bool timedOut, const std::string& err, const fs::path& caseDir, const fs::path& outDir,
                 bool isRun) {
  if (timedOut) return {Outcome::kFailure, "timeout"};
  if (WIFSIGNALED(status)) return {Outcome::kFailure, std::string("signal ") + std::to_string(WTERMSIG(status))};
  if (err.find("Sanitizer") != std::string::npos || err.find("runtime error:") != std::string::npos) {
    return {Outcome::kFailure, "sanitizer report"};
  }
  const int code = WEXITSTATUS(status);
  if (code == 0) {
    if (!isRun) return {Outcome::kOk, ""};
    const std::string csv = readFile(outDir / "trajectory.csv"), summary = readFile(outDir / "summary.json");
    if (csv.empty() || summary.empty()) return {Outcome::kFailure, "exit 0 without outputs"};
    for (const char* bad : {"nan", "inf", "NaN", "Inf"}) {
      if (csv.find(bad) != std::string::npos)
        return {Outcome::kFailure, std::string("'") + bad + "' in trajectory.csv"};
    }
    if (summary.find("\"complete\": true") == std::string::npos) return {Outcome::kFailure, "summary not complete"};
    return {Outcome::kOk, ""};
  }
  const std::size_t lines = static_cast<std::size_t>(std::count(err.begin(), err.end(), '\n'));
  if (code == 2) {
    if (lines != 1 || err.rfind("srpgnc: error: ", 0) != 0)
      return {Outcome::kFailure, "exit 2 without one error line: " + err};
    if (err.find(caseDir.string()) == std::string::npos) return {Outcome::kFailure, "message names no file: " + err};
    return {Outcome::kInputError, ""};
  }
  if (code == 3) {
    if (err.find("numerical_failure") == std::string::npos && err.find("non_finite_state") == std::string::npos) {
      return {Outcome::kFailure, "exit 3 without an event: " + err};
    }
    return {Outcome::kNumerical, ""};
  }
  return {Outcome::kFailure, "exit " + std::to_string(code) + ": " + err};
}

//! A small closed mesh (octahedron refined twice, radius 0.28 km: inside the 290 m impact sphere) in OBJ form.
std::string sphereObj() {
  std::vector<std::array<double, 3>> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 3>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < 2; ++level) {
    std::map<std::pair<int, int>, int> mid;
    const auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      std::array<double, 3> m{};
      double n = 0.0;
      for (int k = 0; k < 3; ++k) {
        m[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] +
                                         v[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)];
        n += m[static_cast<std::size_t>(k)] * m[static_cast<std::size_t>(k)];
      }
      for (double& c : m) c /= std::sqrt(n);
      v.push_back(m);
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& t : f) {
      const int a = middle(t[0], t[1]), b = middle(t[1], t[2]), c = middle(t[2], t[0]);
      g.push_back({t[0], a, c});
      g.push_back({a, t[1], b});
      g.push_back({c, b, t[2]});
      g.push_back({a, b, c});
    }
    f = g;
  }
  std::ostringstream out;
  out.precision(12);
  for (const auto& p : v) out << "v " << 0.28 * p[0] << " " << 0.28 * p[1] << " " << 0.28 * p[2] << "\n";
  for (const auto& t : f) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string cli, source, keep;
  long mutants = 300, first = 0;
  unsigned long seed = 20261214;
  unsigned jobs = 2;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k], v = argv[k + 1];
    if (a == "--cli")
      cli = v;
    else if (a == "--source")
      source = v;
    else if (a == "--mutants")
      mutants = std::stol(v);
    else if (a == "--first")
      first = std::stol(v);
    else if (a == "--seed")
      seed = std::stoul(v);
    else if (a == "--jobs")
      jobs = static_cast<unsigned>(std::stoul(v));
    else if (a == "--keep")
      keep = v;
  }
  if (cli.empty() || source.empty()) {
    std::fprintf(
        stderr, "usage: srpgnc_fuzz_inputs --cli PATH --source DIR [--mutants N] [--seed S] [--jobs J] [--keep DIR]\n");
    return 2;
  }
  const fs::path src(source);
  const fs::path paper = src / "scenarios/paper";
  const std::string body = readFile(src / "scenarios/bodies/bennu.yaml");
  const std::string field = readFile(src / "data/bennu/bennu_radar_16x16.csv");
  const std::string mesh = sphereObj();
  std::vector<std::string> scenarios;
  for (const char* name :
       {"s0_uncontrolled.yaml", "s1_stationkeeping_constant_gain.yaml", "s2_stationkeeping_qlaw.yaml",
        "s2_cvode_adams.yaml", "s3_transfer_osirisrex.yaml", "s4_transfer_hayabusa.yaml"}) {
    std::string t = readFile(paper / name);
    // Short runs (the checks are about input handling, not dynamics).
    const std::size_t at = t.find("duration_day:");
    t.replace(at, t.find('\n', at) - at, "duration_day: 0.2");
    scenarios.push_back(t);
  }
  const fs::path root = fs::temp_directory_path() / ("srpgnc_fuzz_" + std::to_string(getpid()));
  fs::create_directories(root);
  std::atomic<long> next{0};
  std::mutex lock;
  std::map<std::string, long> counts;
  std::vector<std::string> failures;
  // The reference campaign of the journal family: its cases.csv, and the journal a kill after
  // its last case would leave (built with the library's own journal format).
  const auto campaignText = [](const fs::path& base) {
    return "name: fz\nbase: " + base.string() +
           "\ncases: 3\nseed: 11\ndispersions:\n  insertion:\n    dv_magnitude_mmps: {distribution: uniform, lo: 2, "
           "hi: 8}\n"
           "    direction: isotropic\n    position_sigma_m: 1.0\n  truth:\n    sigma_scale: {distribution: normal, "
           "mean: 1, sigma: 0.05}\n"
           "    rho: {distribution: uniform, lo: 0.4, hi: 0.6}\n";
  };
  const fs::path refDir = root / "journal_reference";
  fs::create_directories(refDir);
  {
    std::string base = scenarios[2];
    const auto at = base.find("duration_day: 0.2");
    base.replace(at, 17, "duration_day: 0.05");
    base.replace(base.find("../bodies/bennu.yaml"), 20,
                 fs::absolute(paper / "../bodies/bennu.yaml").lexically_normal().string());
    const std::string rel = "../../data/bennu/bennu_radar_16x16.csv";
    base.replace(base.find(rel), rel.size(), fs::absolute(paper / rel).lexically_normal().string());
    writeFile(refDir / "base.yaml", base);
    writeFile(refDir / "campaign.yaml", campaignText(refDir / "base.yaml"));
  }
  bool refTimedOut = false;
  if (runProcess({cli, "campaign", (refDir / "campaign.yaml").string(), "--out", (refDir / "out").string(), "--quiet",
                  "--jobs", "1"},
                 refDir / "stderr.txt", 120.0, refTimedOut) != 0) {
    std::fprintf(stderr, "the reference campaign failed: %s\n", readFile(refDir / "stderr.txt").c_str());
    return 1;
  }
  const auto withoutWall = [](const std::string& csv) {
    std::string out;
    std::stringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
      out += line.substr(0, before) + line.substr(last) + "\n";
    }
    return out;
  };
  const std::string referenceCases = withoutWall(readFile(refDir / "out/cases.csv"));
  std::string referenceJournal;
  {
    const srpgnc::io::CampaignSpec spec = srpgnc::io::loadCampaign((refDir / "campaign.yaml").string());
    std::stringstream rows(readFile(refDir / "out/cases.csv"));
    std::string header, line;
    std::getline(rows, header);
    referenceJournal = srpgnc::io::journalHeader(spec) + header + "\n";
    while (std::getline(rows, line)) referenceJournal += srpgnc::io::journalLine(line);
  }
  const char* families[] = {"scenario", "body",    "coefficients", "mesh",
                            "campaign", "journal", "anchors",      "special files"};
  const auto worker = [&] {
    for (long k; (k = first + next++) < first + mutants;) {
      std::mt19937_64 rng(seed * 1000003ULL + static_cast<unsigned long>(k));
      const fs::path dir = root / ("case" + std::to_string(k));
      fs::create_directories(dir);
      const int target = static_cast<int>(rng() % 8);  // families[]
      const auto mutateN = [&](std::string text) {
        const int n = 1 + static_cast<int>(rng() % 3);
        for (int j = 0; j < n; ++j) text = mutate(text, rng);
        return text;
      };
      std::string scenario = scenarios[rng() % scenarios.size()];
      const fs::path bodyPath = dir / "body.yaml", fieldPath = dir / "field.csv", meshPath = dir / "shape.obj";
      writeFile(bodyPath, target == 1 ? mutateN(body) : body);
      writeFile(fieldPath, target == 2 ? mutateN(field) : field);
      writeFile(meshPath, target == 3 ? mutateN(mesh) : mesh);
      const auto replace = [](std::string& t, const std::string& from, const std::string& to) {
        if (const std::size_t at = t.find(from); at != std::string::npos) t.replace(at, from.size(), to);
      };
      replace(scenario, "../bodies/bennu.yaml", bodyPath.string());
      replace(scenario, "../../data/bennu/bennu_radar_16x16.csv", fieldPath.string());
      std::vector<std::string> args;
      bool isRun = true;
      bool mustRefuse = false;   // anchors, special files: exit 2 and nothing else
      bool journalCase = false;  // exit 0 must give the reference cases.csv
      if (target == 3 && rng() % 2 == 0) {
        args = {cli,
                "gravity-from-shape",
                meshPath.string(),
                "--degree",
                "4",
                "--mu",
                "4",
                "--ref-radius-m",
                "auto",
                "--out",
                (dir / "out.csv").string()};
        isRun = false;
      } else if (target == 4) {  // a mutated campaign file over a short base
        replace(scenario, "duration_day: 0.2", "duration_day: 0.05");
        writeFile(dir / "base.yaml", scenario);
        writeFile(dir / "campaign.yaml", mutateN(campaignText(dir / "base.yaml")));
        args = {cli,
                "campaign",
                (dir / "campaign.yaml").string(),
                "--out",
                (dir / "out").string(),
                "--quiet",
                "--jobs",
                "1",
                "--cases",
                "3"};
        isRun = false;
      } else if (target == 5) {  // the reference campaign resumed from a mutated journal
        fs::create_directories(dir / "out");
        writeFile(dir / "out/cases.partial.csv", mutateN(referenceJournal));
        args = {
            cli, "campaign", (refDir / "campaign.yaml").string(), "--out", (dir / "out").string(), "--quiet", "--jobs",
            "1", "--resume"};
        isRun = false;
        journalCase = true;
      } else if (target == 6) {  // an anchor on one key's value, an alias as another's
        std::vector<std::string> lines = splitLines(scenario);
        std::vector<std::size_t> keyLines;
        for (std::size_t j = 0; j < lines.size(); ++j) {
          const std::string& l = lines[j];
          const std::size_t colon = l.find(": ");
          if (colon != std::string::npos && l.find('#') > colon && l.find_first_not_of(' ') < colon &&
              colon + 2 < l.size())
            keyLines.push_back(j);
        }
        const std::size_t a = keyLines[rng() % keyLines.size()], b = keyLines[rng() % keyLines.size()];
        lines[a].insert(lines[a].find(": ") + 2, "&fz ");
        if (rng() % 2 == 0 && b > a) lines[b] = lines[b].substr(0, lines[b].find(": ") + 2) + "*fz";
        scenario = joinLines(lines);
        writeFile(dir / "case.yaml", scenario);
        args = {cli, "run", (dir / "case.yaml").string(), "--out", (dir / "out").string(), "--quiet"};
        mustRefuse = true;
      } else if (target == 7) {  // a special file where a file is expected
        const fs::path special = dir / "special";
        switch (rng() % 4) {
          case 0:
            mkfifo(special.c_str(), 0600);
            break;
          case 1:
            fs::create_symlink("/dev/zero", special);
            break;
          case 2:
            fs::create_directory(special);
            break;
          default:
            fs::create_symlink(special, special);
            break;  // a loop of one
        }
        const int where = static_cast<int>(rng() % 3);  // the scenario itself, its body, its field
        if (where == 1) replace(scenario, bodyPath.string(), special.string());
        if (where == 2) replace(scenario, fieldPath.string(), special.string());
        writeFile(dir / "case.yaml", scenario);
        args = {cli, rng() % 2 == 0 ? "run" : "validate", where == 0 ? special.string() : (dir / "case.yaml").string()};
        if (args[1] == "run") args.insert(args.end(), {"--out", (dir / "out").string(), "--quiet"});
        mustRefuse = true;
      } else {
        if (target == 3) {  // a polyhedron run on the mutated mesh
          replace(scenario, "  model: spherical_harmonics", "  model: polyhedron");
          replace(scenario, "  file: " + fieldPath.string(), "  shape_file: " + meshPath.string());
          replace(scenario, "  degree: 16\n", "");
          replace(scenario, "duration_day: 0.2", "duration_day: 0.02");
        }
        if (target == 0) scenario = mutateN(scenario);
        writeFile(dir / "case.yaml", scenario);
        args = {cli, "run", (dir / "case.yaml").string(), "--out", (dir / "out").string(), "--quiet"};
      }
      bool timedOut = false;
      const int status = runProcess(args, dir / "stderr.txt", 30.0, timedOut);
      // Every message names a file of the case's folder (the journal family's campaign file is the reference's).
      Outcome o =
          classify(status, timedOut, readFile(dir / "stderr.txt"), target == 5 ? root : dir, dir / "out", isRun);
      if (mustRefuse && o.kind != Outcome::kFailure && o.kind != Outcome::kInputError) {
        o = {Outcome::kFailure, std::string(families[target]) + ": accepted: " + readFile(dir / "stderr.txt")};
      }
      if (journalCase && o.kind == Outcome::kOk && withoutWall(readFile(dir / "out/cases.csv")) != referenceCases) {
        o = {Outcome::kFailure, "a mutated journal changed the results"};
      }
      if (target == 4 && o.kind == Outcome::kOk &&
          (readFile(dir / "out/campaign.json").empty() ||
           readFile(dir / "out/cases.csv").find("nan") != std::string::npos)) {
        o = {Outcome::kFailure, "campaign exit 0 without its files, or a nan in cases.csv"};
      }
      if (isRun && target != 7 && o.kind != Outcome::kFailure) {
        // `validate` makes every check `run` makes: it refuses (exit 2) exactly what run refuses.
        bool validateTimedOut = false;
        const int v =
            runProcess({cli, "validate", (dir / "case.yaml").string()}, dir / "validate.txt", 30.0, validateTimedOut);
        const bool validateRefused = !validateTimedOut && WIFEXITED(v) && WEXITSTATUS(v) == 2;
        const bool validateAccepted = !validateTimedOut && WIFEXITED(v) && WEXITSTATUS(v) == 0;
        const bool runRefused = o.kind == Outcome::kInputError;
        if (!(runRefused ? validateRefused : validateAccepted)) {
          o = {Outcome::kFailure, std::string("validate ") + (validateAccepted ? "accepts" : "refuses") + " what run " +
                                      (runRefused ? "refuses" : "accepts") + ": " + readFile(dir / "validate.txt")};
        }
      }
      const char* names[] = {"exit 0, finite outputs", "exit 2, named input error", "exit 3, numerical event",
                             "FAILURE"};
      {
        std::lock_guard<std::mutex> g(lock);
        ++counts[names[o.kind]];
        ++counts[std::string("  family ") + families[target] + ": " + names[o.kind]];
        if (o.kind == Outcome::kFailure) {
          failures.push_back("mutant " + std::to_string(k) + " (" + families[target] + ", " + std::string(args[1]) +
                             "): " + o.detail);
          if (!keep.empty()) {
            std::error_code ec;
            fs::create_directories(keep, ec);
            fs::copy(dir, fs::path(keep) / dir.filename(),
                     fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
          }
        }
      }
      fs::remove_all(dir);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  fs::remove_all(root);
  std::printf("%ld mutants from %ld (seed %lu):\n", mutants, first, seed);
  for (const auto& [name, n] : counts) std::printf("  %-28s %ld\n", name.c_str(), n);
  for (std::size_t k = 0; k < failures.size() && k < 20; ++k) std::printf("  %s\n", failures[k].c_str());
  const long bad = counts.count("FAILURE") != 0 ? counts["FAILURE"] : 0;
  fs::remove_all(refDir);
  std::printf("%ld passed, %ld failed\n", mutants - bad, bad);
  return bad == 0 ? 0 : 1;
}
