// A mutation fuzzer over every example study and scene under studies/: each mutation deletes a key or
// an array element, gives a value the wrong type, zero, a negative, huge, tiny or non-finite number,
// an unknown name, an empty or a long array. Every mutated file goes through `demcal validate` and,
// for a scene that still reads as valid, `demcal simulate --max-steps` in a child process. demcal must
// never end on a signal, an internal error (exit 3) or past a timeout, nor allocate past an address-space
// limit (it would end in std::bad_alloc, an internal error); every refusal (exit 2) names the mutated
// file and a JSON path. Deterministic: a fixed seed picks every mutation.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kMutations = 300;
constexpr unsigned kSeed = 20261217;
constexpr int kMaxSteps = 60;             // per simulation of a scene that stays valid
constexpr int kTimeoutSeconds = 20;       // a child still running then is a hang
constexpr rlim_t kAddressSpace = 6ull << 30;  // [bytes] per child; more is allocation without bound
// Validated but not simulated: preparing its full-size bed takes 16 s even at the step cap (a unit test
// cannot afford it twenty times); its coarse twin, plow_body_seed001_coarse.json, is simulated.
const char* kValidateOnly = "plow_body_seed001.json";

struct Outcome {
  bool signalled = false;
  bool timed_out = false;
  int code = 0;
  std::string out;  // stdout and stderr together
};

// Runs demcal with `args` in a child: one OpenMP thread, an address-space limit, killed after the timeout.
Outcome run_child(const std::vector<std::string>& args) {
  // The child's output goes to a fresh temporary file: mkstemp replaces the trailing six X's with a
  // unique suffix and opens it; the file is removed below once read.
  char log_template[] = "/tmp/demcal_fuzz_log_XXXXXX";
  const int log = mkstemp(log_template);
  if (log < 0) {
    ADD_FAILURE() << "cannot create a temporary file for the child's output: " << std::strerror(errno);
    return {};
  }
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(log, 1);
    dup2(log, 2);
    const rlimit as{kAddressSpace, kAddressSpace};
    setrlimit(RLIMIT_AS, &as);
    setenv("OMP_NUM_THREADS", "1", 1);
    setenv("OMP_WAIT_POLICY", "passive", 1);
    std::vector<char*> argv{const_cast<char*>(DEMCAL_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    alarm(kTimeoutSeconds);  // SIGALRM ends a hang; reported as a timeout below
    execv(DEMCAL_EXE, argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Outcome o;
  if (WIFSIGNALED(status)) {
    o.signalled = WTERMSIG(status) != SIGALRM;
    o.timed_out = WTERMSIG(status) == SIGALRM;
    o.code = 128 + WTERMSIG(status);
  } else {
    o.code = WEXITSTATUS(status);
  }
  std::ifstream in(log_template);
  std::stringstream text;
  text << in.rdbuf();
  o.out = text.str();
  close(log);
  fs::remove(log_template);
  return o;
}

// A key as a JSON pointer token (RFC 6901): "~" is "~0", "/" is "~1".
std::string escape(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

// Every JSON pointer in `j` (the root excluded), in document order.
void pointers(const json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object())
    for (const auto& [k, v] : j.items()) {
      const std::string p = at + "/" + escape(k);
      out.push_back(p);
      pointers(v, p, out);
    }
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = at + "/" + std::to_string(i);
      out.push_back(p);
      pointers(j[i], p, out);
    }
}

// One mutation of `doc`; returns its description and sets `text` to the file to write. Non-finite
// numbers cannot be JSON values: they are written as literals a user might type (NaN, 1e999).
std::string mutate(json doc, std::mt19937& rng, std::string& text) {
  std::vector<std::string> all;
  pointers(doc, "", all);
  const std::string at = all[rng() % all.size()];
  const json::json_pointer ptr(at);
  json& v = doc[ptr];
  const int op = int(rng() % 13);
  std::string what;
  std::string literal;  // text that replaces the value in the written file
  switch (op) {
    case 0: {
      json& parent = doc[ptr.parent_pointer()];
      if (parent.is_object()) parent.erase(ptr.back());
      else parent.erase(parent.begin() + std::stol(ptr.back()));
      what = "delete";
      break;
    }
    case 1: v = "not a number"; what = "string"; break;
    case 2: v = rng() % 2 ? json(true) : json(nullptr); what = "bool/null"; break;
    case 3: v = json::object({{"x", 1}}); what = "object"; break;
    case 4: v = 0; what = "zero"; break;
    case 5: v = v.is_number() ? json(-v.get<double>()) : json(-1); what = "negative"; break;
    case 6: v = std::vector<double>{1e300, 9.2e18, 2147483648.0, 1e15}[rng() % 4]; what = "huge"; break;
    case 7: v = 1e-300; what = "tiny"; break;
    case 8: literal = std::vector<std::string>{"1e999", "-1e999", "NaN", "Infinity"}[rng() % 4]; what = "non-finite"; break;
    case 9: v = "no_such_name"; what = "unknown name"; break;
    case 10: v = json::array(); what = "empty array"; break;
    case 11: {
      // A long array: its own element (or itself) repeated, as pasting in a loop would give.
      const json item = v.is_array() && !v.empty() ? v[0] : v;
      v = json::array();
      for (int k = 0; k < 1000; ++k) v.push_back(item);
      what = "long array";
      break;
    }
    default: v = json::array({1e300, -1e300, 0}); what = "huge vector"; break;
  }
  if (literal.empty()) {
    text = doc.dump(1);
  } else {
    v = "@@LITERAL@@";
    text = doc.dump(1);
    text.replace(text.find("\"@@LITERAL@@\""), 13, literal);
  }
  return what + " at " + at;
}

std::vector<fs::path> example_files(const fs::path& studies) {
  std::vector<fs::path> files;
  for (const fs::path& dir : {studies, studies / "scenes"})
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".json" && e.path().filename() != "schema.json")
        files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzInputs, MutatedExamplesAreRefusedOrRunNeverCrash) {
  // A copy of studies/, so mutated files sit where their relative references (scene files, STL
  // meshes, CSV targets) resolve, and the bed caches they write stay out of the source tree.
  const fs::path root = fs::temp_directory_path() / ("demcal_fuzz_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  fs::copy(fs::path(DEMCAL_SOURCE_DIR) / "studies", root / "studies", fs::copy_options::recursive);
  const std::vector<fs::path> files = example_files(root / "studies");
  ASSERT_FALSE(files.empty());
  const fs::path cwd = fs::current_path();
  fs::current_path(root);  // relative cache folders land here

  std::mt19937 rng(kSeed);
  int refused = 0, valid = 0, simulated = 0, unstable = 0, capped = 0;
  std::vector<std::string> failures;
  for (int m = 0; m < kMutations; ++m) {
    const fs::path& original = files[std::size_t(m) % files.size()];
    std::ifstream in(original);
    const json doc = json::parse(in);
    std::string text;
    const std::string what = mutate(doc, rng, text);
    const fs::path file = original.parent_path() / ("fuzz_" + std::to_string(m) + ".json");
    std::ofstream(file) << text;
    const std::string label = "mutation " + std::to_string(m) + " of " + original.filename().string() + " (" + what + ")";
    const bool scene = doc.contains("test") && !doc.contains("tests");

    auto check = [&](const Outcome& o, const char* verb) {
      if (o.signalled || o.timed_out || o.code == 3 || o.code > 3 || o.code < 0)
        failures.push_back(label + ": demcal " + verb + " ended " +
                           (o.timed_out ? "past the timeout" : "with code " + std::to_string(o.code)) + ":\n" + o.out);
      if (o.code == 2) {
        ++refused;
        const bool names_file = o.out.find(file.string() + ": ") != std::string::npos;
        const bool names_path = o.out.find(": /") != std::string::npos || o.out.find("malformed JSON") != std::string::npos;
        if (!names_file || !names_path) failures.push_back(label + ": refusal names no file or JSON path:\n" + o.out);
      }
    };
    const Outcome v = run_child({"validate", file.string()});
    check(v, "validate");
    if (v.code == 0) ++valid;
    if (v.code == 0 && scene && original.filename() != kValidateOnly) {
      const Outcome s = run_child({"simulate", file.string(), "--max-steps", std::to_string(kMaxSteps)});
      check(s, "simulate");
      ++simulated;
      if (s.code == 1) ++unstable;
      if (s.out.find("\"status\": \"step_cap\"") != std::string::npos) ++capped;
    }
    fs::remove(file);
  }
  fs::current_path(cwd);
  fs::remove_all(root);
  std::cout << "fuzz: " << kMutations << " mutations of " << files.size() << " files: " << refused
            << " refusals, " << valid << " still valid, " << simulated << " simulated (" << capped
            << " stopped at the step cap, " << unstable << " ended unstable), " << failures.size() << " failures\n";
  for (const std::string& f : failures) ADD_FAILURE() << f;
}

}  // namespace
