// The hostile-input corpus test (issue 15): every file of tests/data/bad/ (MANIFEST.tsv), and the large ones
// tests/data/bad/make_large.sh writes at test time, through every command that reads it: the CLI's and the
// editor's open path (`zooworld --screenshot`). For each run it asserts:
//   - no signal (a crash), no sanitizer report (ASan / UBSan builds: counted as a crash) and no hang (a watchdog
//     kills a run after kHangSeconds: reported as a hang);
//   - the exit status the manifest expects: 1 for an error, 0 for an input that must be read ("ok");
//   - for an error: the message names the file ("NAME:", "NAME " or, for its sidecar, "NAME."), contains the manifest's
//   fault text
//     (a line number "NAME:7:", a JSON pointer, a joint, an option), is at most kMaxMessageBytes, and never
//     says "internal error" or "terminate called";
//   - bounded work: at most kMaxCpuSeconds of CPU and kMaxRssMb of peak memory (getrusage of the child) more
//     than the same program needs to open the good base input. These are assertions that the work is
//     bounded by the input's size, not timings: the limits are an order of magnitude above a normal run.
// --relaxed (sanitizer builds) keeps every check but the CPU and memory bounds (and stops a runaway child with
// ASan's hard_rss_limit_mb instead of RLIMIT_AS, under which ASan cannot start).
//
// usage: corpus_test --manifest tests/data/bad/MANIFEST.tsv --cli zooworld-cli [--editor zooworld [--only-editor]]
//                    --work DIR [--relaxed] [--only SUBSTRING]
// The editor runs need a display (xvfb-run).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr double kMaxCpuSeconds = 2.0;
constexpr double kMaxRssMb = 200.0;
constexpr int kHangSeconds = 60;
constexpr size_t kMaxMessageBytes = 1024;

struct Options {
  fs::path manifest, work;
  std::string cli, editor, only;
  bool relaxed = false, only_editor = false;
};

struct Entry {
  int line = 0;
  std::string file;      // path relative to the manifest's folder, "gen/..." (make_large.sh), absolute, or CLI args
  std::string reader;    // mesh skeleton constraints attachment project cli
  std::string commands;  // "*" or a comma list of command names
  std::string expect;    // "ok" or the fault text the message must contain
};

struct Outcome {
  bool signalled = false, hung = false;
  int exit_code = -1, signal = 0;
  double cpu_s = 0, rss_mb = 0, wall_s = 0;
  std::string err;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Splits a command line into words; "..." groups words (no escapes needed by the manifest).
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, any = false;
  for (char c : s) {
    if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any) out.push_back(cur);
      cur.clear();
      any = false;
    } else {
      cur += c;
      any = true;
    }
  }
  if (any) out.push_back(cur);
  return out;
}

/// Runs argv with stdin from /dev/null, stderr (and stdout) captured, under a watchdog.
Outcome run(const std::vector<std::string>& argv, const fs::path& work, bool limit_memory) {
  const fs::path err_path = work / "stderr.txt", out_path = work / "stdout.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int in = open("/dev/null", O_RDONLY), out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    // A hard stop well above the asserted bounds, so that a runaway input cannot take the machine down.
    if (limit_memory) {
      const rlimit as{4ull << 30, 4ull << 30};
      setrlimit(RLIMIT_AS, &as);
    }
    const rlimit cpu{kHangSeconds, kHangSeconds};
    setrlimit(RLIMIT_CPU, &cpu);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  Outcome o;
  int status = 0;
  rusage ru{};
  while (true) {
    const pid_t r = wait4(pid, &status, WNOHANG, &ru);
    if (r == pid) break;
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(kHangSeconds)) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      o.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
  o.rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  if (WIFSIGNALED(status)) {
    o.signalled = !o.hung;
    o.signal = WTERMSIG(status);
    if (o.signal == SIGXCPU) o.hung = true, o.signalled = false;
  } else if (WIFEXITED(status)) {
    o.exit_code = WEXITSTATUS(status);
  }
  o.err = read_all(err_path);
  return o;
}

struct Command {
  std::string name;
  bool editor = false;
  std::vector<std::string> args;  // with {F} for the input, {B} base folder, {T} scratch folder
};

/// The commands that read each kind of input.
std::map<std::string, std::vector<Command>> commands_by_reader() {
  return {
      {"mesh",
       {{"info", false, {"info", "{F}"}},
        {"rig", false, {"rig", "{F}", "--skeleton", "{B}/tube.txt", "-o", "{T}/out.zoo"}},
        {"deform", false, {"deform", "{F}", "--constraints", "{B}/tube.constraints", "-o", "{T}/out.off"}},
        {"editor", true, {"--screenshot", "{T}/shot.png", "--size", "64x64", "{F}"}}}},
      {"skeleton",
       {{"pseudo", false, {"pseudo", "{F}", "-o", "{T}/pseudo.off"}},
        {"rig", false, {"rig", "{B}/tube.off", "--skeleton", "{F}", "-o", "{T}/out.zoo"}},
        {"editor", true, {"--screenshot", "{T}/shot.png", "--size", "64x64", "--skeleton", "{F}", "{B}/tube.off"}}}},
      {"constraints", {{"deform", false, {"deform", "{B}/tube.off", "--constraints", "{F}", "-o", "{T}/out.off"}}}},
      {"attachment", {{"weights", false, {"weights", "{T}/base/tube.zoo", "--import", "{F}"}}}},
      {"project",
       {{"pose", false, {"pose", "{F}", "-o", "{T}/posed.obj"}},
        {"frame", false, {"pose", "{F}", "--frame", "3", "-o", "{T}/posed.obj"}},
        {"export", false, {"export", "{F}", "-o", "{T}/anim.glb"}},
        {"weights", false, {"weights", "{F}", "--export", "{T}/attachment.out"}},
        {"editor", true, {"--screenshot", "{T}/shot.png", "--size", "64x64", "{F}"}}}},
  };
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

struct Totals {
  int inputs = 0, runs = 0, clear_errors = 0, read_ok = 0, crashes = 0, hangs = 0, failures = 0;
};

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--manifest")
      opt.manifest = value();
    else if (a == "--cli")
      opt.cli = value();
    else if (a == "--editor")
      opt.editor = value();
    else if (a == "--work")
      opt.work = value();
    else if (a == "--only")
      opt.only = value();
    else if (a == "--relaxed")
      opt.relaxed = true;
    else if (a == "--only-editor")
      opt.only_editor = true;
    else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  if (opt.manifest.empty() || opt.cli.empty() || opt.work.empty()) {
    std::cerr << "usage: corpus_test --manifest FILE --cli PATH [--editor PATH] --work DIR [--relaxed] [--only S]\n";
    return 2;
  }
  if (opt.relaxed) {
    // AddressSanitizer reserves terabytes of address space, so a sanitizer build runs without RLIMIT_AS; its own
    // hard RSS limit is the stop for a runaway input instead (a report, so a failure).
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string options = (asan && *asan ? std::string(asan) + ":" : std::string()) + "hard_rss_limit_mb=4096";
    setenv("ASAN_OPTIONS", options.c_str(), 1);
  }
  const fs::path corpus = opt.manifest.parent_path();
  fs::remove_all(opt.work);
  fs::create_directories(opt.work / "scratch");
  const fs::path scratch = fs::absolute(opt.work / "scratch"), gen = fs::absolute(opt.work / "gen");
  const fs::path base = fs::absolute(corpus / "base");

  // The large inputs, written now (not kept in git).
  const std::string make = "bash '" + (corpus / "make_large.sh").string() + "' '" + gen.string() + "'";
  if (std::system(make.c_str()) != 0) {
    std::cerr << "FAIL: " << make << "\n";
    return 1;
  }

  // Manifest.
  std::vector<Entry> entries;
  {
    std::ifstream in(opt.manifest);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty() || line[0] == '#') continue;
      const auto f = split(line, '\t');
      if (f.size() != 4) {
        std::cerr << opt.manifest.string() << ":" << n << ": expected 4 tab-separated fields\n";
        return 2;
      }
      entries.push_back({n, f[0], f[1], f[2], f[3]});
    }
  }
  // Every corpus file is listed (a file without an expected outcome would test nothing).
  int unlisted = 0;
  for (const auto& e : fs::recursive_directory_iterator(corpus)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), corpus).generic_string();
    if (rel.rfind("base/", 0) == 0 || rel == "MANIFEST.tsv" || rel == "make_large.sh" || rel == "make_small.py" ||
        rel == "README.md")
      continue;
    bool listed = false;
    for (const auto& en : entries) listed = listed || en.file == rel;
    if (!listed) {
      std::cerr << "FAIL: " << rel << " is not in the manifest\n";
      ++unlisted;
    }
  }

  const auto by_reader = commands_by_reader();
  Totals t;
  t.failures = unlisted;
  // The good base inputs give each program's own CPU and memory use, which the bounds are relative to.
  std::map<std::string, Outcome> baseline;
  auto program = [&](const Command& c) { return c.editor ? opt.editor : opt.cli; };
  auto expand = [&](const Command& c, const std::string& file) {
    std::vector<std::string> words{program(c)};
    for (const auto& a : c.args)
      words.push_back(
          replace_all(replace_all(replace_all(a, "{F}", file), "{B}", base.string()), "{T}", scratch.string()));
    return words;
  };
  auto reset_scratch = [&] {
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    fs::copy(base, scratch / "base", fs::copy_options::recursive);
  };
  {
    // The CLI rigging the base mesh (its heaviest step on a small input); the editor opening the base project.
    const Command cli{"rig", false, {"rig", "{F}", "--skeleton", "{B}/tube.txt", "-o", "{T}/out.zoo"}};
    const Command editor{"editor", true, {"--screenshot", "{T}/shot.png", "--size", "64x64", "{F}"}};
    for (const auto& [key, c, input] :
         {std::tuple{"cli", cli, base / "tube.off"}, std::tuple{"editor", editor, base / "tube.zoo"}}) {
      if (c.editor && opt.editor.empty()) continue;
      reset_scratch();
      const Outcome o = run(expand(c, input.string()), opt.work, !c.editor && !opt.relaxed);
      if (o.exit_code != 0) {
        std::cerr << "FAIL: the base input does not work with " << key << ": " << o.err << "\n";
        return 1;
      }
      baseline[key] = o;
      std::cout << "baseline " << key << ": " << o.cpu_s << " s CPU, " << o.rss_mb << " MB\n";
    }
  }

  std::map<std::string, bool> seen_inputs;
  for (const Entry& e : entries) {
    if (!opt.only.empty() && e.file.find(opt.only) == std::string::npos) continue;
    std::vector<std::pair<Command, std::string>> runs;  // command, input path
    if (e.reader == "cli") {
      if (opt.only_editor) continue;
      runs.push_back({Command{"cli", false, words(e.file)}, ""});
    } else {
      const auto it = by_reader.find(e.reader);
      if (it == by_reader.end()) {
        std::cerr << opt.manifest.string() << ":" << e.line << ": unknown reader '" << e.reader << "'\n";
        return 2;
      }
      std::string path = e.file.rfind("gen/", 0) == 0     ? (gen / e.file.substr(4)).string()
                         : fs::path(e.file).is_absolute() ? e.file
                                                          : fs::absolute(corpus / e.file).string();
      const auto wanted = split(e.commands, ',');
      for (const auto& c : it->second) {
        if (c.editor ? opt.editor.empty() : opt.only_editor) continue;
        if (e.commands != "*" && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end()) continue;
        runs.push_back({c, path});
      }
    }
    if (!seen_inputs[e.file]) ++t.inputs;
    seen_inputs[e.file] = true;
    for (const auto& [cmd, path] : runs) {
      reset_scratch();
      const auto words = expand(cmd, path);
      const Outcome o = run(words, opt.work, !cmd.editor && !opt.relaxed);
      ++t.runs;
      std::string why;
      const std::string name = e.reader == "cli" ? std::string() : fs::path(path).filename().string();
      if (o.hung)
        ++t.hangs, why = "hang (killed after " + std::to_string(kHangSeconds) + " s)";
      else if (o.signalled)
        ++t.crashes, why = std::string("crash: signal ") + strsignal(o.signal);
      // A sanitizer report exits 1 (ASan's and UBSan's default exit code), like a clear error: found by its text.
      else if (o.err.find("Sanitizer") != std::string::npos || o.err.find("runtime error:") != std::string::npos)
        ++t.crashes, why = "a sanitizer report";
      else if (o.err.find("internal error") != std::string::npos || o.err.find("terminate called") != std::string::npos)
        why = "an internal error";
      else if (e.expect == "ok" && o.exit_code != 0)
        why = "exit " + std::to_string(o.exit_code) + ", expected 0";
      else if (e.expect != "ok" && o.exit_code != 1)
        why = "exit " + std::to_string(o.exit_code) + ", expected 1";
      else if (e.expect != "ok" && !name.empty() && o.err.find(name + ":") == std::string::npos &&
               o.err.find(name + " ") == std::string::npos && o.err.find(name + ".") == std::string::npos)
        why = "the message does not name the file " + name;
      else if (e.expect != "ok" && o.err.find(e.expect) == std::string::npos)
        why = "the message lacks '" + e.expect + "'";
      else if (o.err.size() > kMaxMessageBytes)
        why = "a message of " + std::to_string(o.err.size()) + " bytes";
      else if (!opt.relaxed) {
        const Outcome& b = baseline[cmd.editor ? "editor" : "cli"];
        if (o.cpu_s > b.cpu_s + kMaxCpuSeconds)
          why = "unbounded work: " + std::to_string(o.cpu_s) + " s of CPU";
        else if (o.rss_mb > b.rss_mb + kMaxRssMb)
          why = "unbounded memory: " + std::to_string(o.rss_mb) + " MB";
      }
      if (why.empty()) {
        (e.expect == "ok" ? t.read_ok : t.clear_errors)++;
        continue;
      }
      ++t.failures;
      std::string shown_cmd;
      for (size_t k = 1; k < words.size(); ++k) shown_cmd += " " + words[k];
      std::cout << "FAIL " << opt.manifest.filename().string() << ":" << e.line << " " << e.file << " [" << cmd.name
                << "]: " << why << "\n  " << (cmd.editor ? "zooworld" : "zooworld-cli") << shown_cmd
                << "\n  stderr: " << o.err.substr(0, 600) << (o.err.size() > 600 ? "..." : "") << "\n";
    }
  }
  std::cout << "corpus: " << t.inputs << " inputs, " << t.runs << " runs: " << t.clear_errors << " clear errors, "
            << t.read_ok << " read as valid, " << t.crashes << " crashes, " << t.hangs << " hangs, " << t.failures
            << " failures\n";
  return t.failures == 0 ? 0 : 1;
}
