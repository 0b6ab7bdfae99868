// The bad-input corpora (issue #15): generates a few hundred damaged inputs of one kind
// (EXR, OBJ, scene, recipe, thresholds) from committed seeds and runs the real passforge
// command line on each in a forked child (passforge's main is linked in, so the ~1 s of
// library start-up is paid once), under 2 GB of address space and a 10 s timeout. Each case
// must exit 0 with a valid output file, or exit 2 (4 for diff's unreadable inputs) with a
// message on stderr and no output (nor temp) file. Usage: bad_input_corpus KIND [COUNT].
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/core.h>

#include "io/oiio_loader.h"

int pf_passforge_main(int argc, char** argv);  // src/cmd/main.cpp, renamed (passforge_main.cpp)

namespace {

namespace fs = std::filesystem;

constexpr double kTimeoutSeconds = 10;
constexpr long kMemoryBytes = 2L << 30;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // ASan reserves terabytes: no RLIMIT_AS, check RSS
#else
constexpr bool kAddressSanitizer = false;
#endif

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), std::streamsize(bytes.size()));
}

struct Case {
  std::string name;   // what was done to which seed
  std::string bytes;  // the damaged input
};

// What one kind runs, and which exit codes mean "refused" and "accepted".
struct Kind {
  std::string inputName;      // the case file's name, e.g. "case.exr"
  std::string outputName;     // the file the command writes on success
  std::set<int> accepted{0};  // exit codes after which the output must be valid
  std::set<int> refused{2};   // exit codes that need a message and no output
  std::function<std::vector<std::string>(const fs::path& input, const fs::path& output)> args;
  std::function<bool(const std::string& output)> valid;  // the output of an accepted case
};

struct Outcome {
  int code = -1;
  int signal = 0;
  bool timedOut = false;
  double seconds = 0;
  long maxRssKb = 0;
};

Outcome runPassforge(const std::vector<std::string>& args, const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  std::fflush(stdout);  // else the child's freopen writes the parent's buffered lines again
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!kAddressSanitizer) {
      rlimit limit{rlim_t(kMemoryBytes), rlim_t(kMemoryBytes)};
      setrlimit(RLIMIT_AS, &limit);
    }
    rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    if (chdir(dir.c_str()) != 0) _exit(127);
    if (!freopen("stdout.txt", "w", stdout) || !freopen("stderr.txt", "w", stderr)) _exit(127);
    std::vector<std::string> storage = args;
    storage.insert(storage.begin(), "passforge");
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    const int code = pf_passforge_main(int(storage.size()), argv.data());
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(code);
  }
  Outcome o;
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > kTimeoutSeconds && !o.timedOut) {
      o.timedOut = true;
      kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.maxRssKb = usage.ru_maxrss;
  if (WIFEXITED(status)) o.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  return o;
}

// ---- mutations ------------------------------------------------------------------------

std::vector<Case> binaryMutations(const std::string& seedName, const std::string& seed,
                                  std::mt19937& rng, int count) {
  std::vector<Case> cases;
  const size_t n = seed.size();
  // A quarter of the cases are cuts: half in the first 512 bytes, half spread over the file.
  const int cuts = std::max(1, count / 8);
  for (int i = 0; i < cuts; ++i) {
    const size_t cut = std::min<size_t>(n, 512) * size_t(i) / size_t(cuts);
    cases.push_back({seedName + fmt::format(": truncated at {}", cut), seed.substr(0, cut)});
  }
  for (int i = 0; i < cuts; ++i) {
    const size_t cut = n * size_t(i + 1) / size_t(cuts + 1);
    cases.push_back({seedName + fmt::format(": truncated at {}", cut), seed.substr(0, cut)});
  }
  // Bit flips, byte smashes and int32 overwrites, denser in the header.
  std::uniform_int_distribution<int> bit(0, 7), kind(0, 3);
  const int32_t extremes[] = {0, -1, 1, 0x7fffffff, int32_t(0x80000000), 65536, 655840, 1 << 20};
  while (int(cases.size()) < count) {
    std::string bytes = seed;
    const bool header = rng() % 2 == 0;
    const size_t limit = header ? std::min<size_t>(n, 400) : n;
    const size_t at = rng() % std::max<size_t>(limit, 1);
    const int k = kind(rng);
    std::string what;
    if (k <= 1) {
      const int b = bit(rng);
      bytes[at] = char(uint8_t(bytes[at]) ^ (1u << b));
      what = seedName + fmt::format(": bit {} flipped at {}", b, at);
    } else if (k == 2) {
      bytes[at] = char(0xff);
      what = seedName + fmt::format(": byte 0xff at {}", at);
    } else {
      const int32_t v = extremes[rng() % std::size(extremes)];
      const size_t p = std::min(at, n >= 4 ? n - 4 : 0);
      if (n >= 4) std::memcpy(&bytes[p], &v, 4);
      what = seedName + fmt::format(": int32 {} at {}", v, p);
    }
    cases.push_back({what, bytes});
  }
  return cases;
}

// Text mutations for JSON and OBJ: extreme numbers, deleted and inserted characters,
// truncation, duplicated and deleted lines, deep nesting.
std::vector<Case> textMutations(const std::string& seedName, const std::string& seed,
                                std::mt19937& rng, int count, bool json, bool nesting) {
  std::vector<Case> cases;
  const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
  std::vector<std::pair<size_t, size_t>> numbers;
  for (auto it = std::sregex_iterator(seed.begin(), seed.end(), number);
       it != std::sregex_iterator(); ++it)
    numbers.emplace_back(size_t(it->position()), size_t(it->length()));
  const char* extremes[] = {"1e999", "-1e999",     "0",          "-1",         "-0",
                            "1e308", "2147483648", "4294967296", "99999999",   "-2147483649",
                            "nan",   "1e-320",     "0.5",        "\"x\"",      "[]",
                            "{}",    "null",       "true",       "2147483647", "-99999999"};
  const char* inserts = json ? "{}[],:\"0.-e \n/\\*" : "/ -.0123456789\nvfnt";
  std::vector<std::string> lines;
  {
    size_t b = 0;
    while (b < seed.size()) {
      size_t e = seed.find('\n', b);
      if (e == std::string::npos) e = seed.size();
      lines.push_back(seed.substr(b, e - b));
      b = e + 1;
    }
  }
  auto joined = [](const std::vector<std::string>& ls) {
    std::string s;
    for (const std::string& l : ls) s += l + "\n";
    return s;
  };
  if (json && nesting) {
    cases.push_back(
        {seedName + ": nested 100000 deep", std::string(100000, '[') + std::string(100000, ']')});
    cases.push_back({seedName + ": objects nested 20000 deep", [] {
                       std::string s;
                       for (int i = 0; i < 20000; ++i) s += "{\"a\":";
                       return s + "1" + std::string(20000, '}');
                     }()});
    cases.push_back(
        {seedName + ": nested 500 deep", std::string(500, '[') + std::string(500, ']')});
  }
  const int cuts = std::max(1, count / 10);
  for (int i = 0; i < cuts; ++i)
    cases.push_back(
        {seedName + fmt::format(": truncated at {}", seed.size() * size_t(i) / size_t(cuts)),
         seed.substr(0, seed.size() * size_t(i) / size_t(cuts))});
  while (int(cases.size()) < count) {
    std::string s = seed;
    std::string what;
    switch (rng() % 6) {
      case 0:
      case 1:
        if (!numbers.empty()) {
          const auto [at, len] = numbers[rng() % numbers.size()];
          const char* v = extremes[rng() % std::size(extremes)];
          s.replace(at, len, v);
          what = seedName + fmt::format(": number at {} -> {}", at, v);
          break;
        }
        [[fallthrough]];
      case 2: {
        const size_t at = rng() % std::max<size_t>(s.size(), 1);
        const size_t len = 1 + rng() % 8;
        s.erase(at, len);
        what = seedName + fmt::format(": {} bytes deleted at {}", len, at);
        break;
      }
      case 3: {
        const size_t at = rng() % (s.size() + 1);
        const char c = inserts[rng() % std::strlen(inserts)];
        s.insert(at, 1, c);
        what = seedName + fmt::format(": '{}' inserted at {}", c == '\n' ? 'N' : c, at);
        break;
      }
      case 4: {
        std::vector<std::string> ls = lines;
        if (ls.empty()) break;
        const size_t i = rng() % ls.size();
        ls.insert(ls.begin() + std::ptrdiff_t(i), ls[i]);
        s = joined(ls);
        what = seedName + fmt::format(": line {} duplicated", i + 1);
        break;
      }
      default: {
        std::vector<std::string> ls = lines;
        if (ls.empty()) break;
        const size_t i = rng() % ls.size();
        ls.erase(ls.begin() + std::ptrdiff_t(i));
        s = joined(ls);
        what = seedName + fmt::format(": line {} deleted", i + 1);
        break;
      }
    }
    cases.push_back({what.empty() ? seedName + ": unchanged" : what, s});
  }
  return cases;
}

// ---- kinds ---------------------------------------------------------------------------

const fs::path kSource = PASSFORGE_SOURCE_DIR;
const fs::path kShared = fs::weakly_canonical(fs::path(PASSFORGE_SOURCE_DIR) / ".." / "shared");

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}
bool isExr(const std::string& bytes) {
  return startsWith(bytes, "\x76\x2f\x31\x01");
}
bool isPng(const std::string& bytes) {
  return startsWith(bytes, "\x89PNG\r\n\x1a\n");
}

std::vector<fs::path> seedsOf(const fs::path& dir, const std::string& glob) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), std::regex(glob)))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Example scene paths made absolute, so a scene works from the case's own directory.
std::string absolutePaths(std::string text) {
  auto replaceAll = [&](const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  replaceAll("\"../../shared/", "\"" + kShared.string() + "/");
  replaceAll("\"baked/", "\"" + (kSource / "examples" / "baked").string() + "/");
  return text;
}

// A scene that renders case.obj under one light, 8x6 at one sample.
const char* kObjScene = R"({
  "options": {"width": 8, "height": 6, "samples": 1},
  "camera": {"eye": [0, 1, 4], "target": [0, 0.5, 0], "fov": 40},
  "lights": [{"name": "key", "type": "point", "position": [1, 3, 3], "color": [1, 1, 1]}],
  "objects": [{"name": "mesh", "type": "mesh", "file": "case.obj"}],
  "instances": [{"name": "mesh", "object": "mesh"}],
  "outputs": {"exr": "out.exr", "passes": ["beauty", "lighting", "data"]}
})";

struct Setup {
  Kind kind;
  std::vector<Case> cases;
  std::function<void(const fs::path& dir)> prepare;  // extra files a case directory needs
};

Setup makeKind(const std::string& name, int count, std::mt19937& rng) {
  Setup s;
  Kind& k = s.kind;
  std::string first;  // the first seed's name: only its cases include deep nesting
  auto perSeed = [&](const std::vector<fs::path>& seeds, auto mutate) {
    if (!seeds.empty()) first = seeds.front().filename().string();
    for (size_t i = 0; i < seeds.size(); ++i) {
      const int share =
          int((size_t(count) * (i + 1)) / seeds.size() - (size_t(count) * i) / seeds.size());
      for (Case& c : mutate(seeds[i].filename().string(), readFile(seeds[i]), share))
        s.cases.push_back(std::move(c));
    }
  };
  const fs::path corpus = kSource / "fuzz" / "corpus";
  const fs::path render = corpus / "exr" / "seed-passforge-render.exr";
  // A render of the case at 8x6, one sample, one thread: the scene and glTF kinds.
  const auto renderSmall = [](const fs::path& in, const fs::path& out) {
    return std::vector<std::string>{
        "render",       in.string(), "-o",        out.string(), "--preview", "none", "-q",
        "--resolution", "8x6",       "--samples", "1",          "--threads", "1"};
  };
  if (name == "exr") {
    k.inputName = "case.exr";
    k.outputName = "out.png";
    k.args = [](const fs::path& in, const fs::path& out) {
      return std::vector<std::string>{"sheet", in.string(), "-o", out.string(),
                                      "-q",    "--threads", "1"};
    };
    k.valid = isPng;
    perSeed(seedsOf(corpus / "exr", "seed-.*\\.exr"),
            [&](const std::string& n, const std::string& b, int c) {
              return binaryMutations(n, b, rng, c);
            });
  } else if (name == "exr-diff") {
    // diff against the undamaged seed: differences (2), layout (3) or unreadable (4).
    // Its JSON report is written on every outcome, so the summary on stdout is the output.
    k.inputName = "case.exr";
    k.outputName = "";
    k.accepted = {0, 2, 3};
    k.refused = {4};
    k.args = [](const fs::path& in, const fs::path&) {
      return std::vector<std::string>{"diff", "seed.exr", in.string()};
    };
    k.valid = [](const std::string& out) { return out.find("result: ") != std::string::npos; };
    const std::vector<fs::path> seeds = seedsOf(corpus / "exr", "seed-.*\\.exr");
    for (size_t i = 0; i < seeds.size(); ++i) {
      const std::string bytes = readFile(seeds[i]);
      const int share =
          int((size_t(count) * (i + 1)) / seeds.size() - (size_t(count) * i) / seeds.size());
      for (Case& c : binaryMutations(seeds[i].filename().string(), bytes, rng, share)) {
        c.name = "seed " + seeds[i].string() + " | " + c.name;
        s.cases.push_back(std::move(c));
      }
    }
    s.prepare = [seeds](const fs::path&) {};
  } else if (name == "obj") {
    k.inputName = "case.obj";
    k.outputName = "out.exr";
    k.args = [](const fs::path&, const fs::path& out) {
      return std::vector<std::string>{
          "render", "scene.json", "-o", out.string(), "--preview", "none", "-q", "--threads", "1"};
    };
    k.valid = isExr;
    perSeed(seedsOf(corpus / "obj", "seed-.*"),
            [&](const std::string& n, const std::string& b, int c) {
              return textMutations(n, b, rng, c, false, false);
            });
    s.prepare = [](const fs::path& dir) { writeFile(dir / "scene.json", kObjScene); };
  } else if (name == "scene") {
    k.inputName = "case.json";
    k.outputName = "out.exr";
    k.args = renderSmall;
    k.valid = isExr;
    // Not textured.json and frosted-glass.json: even undamaged they render for 10-20 s at 8x6
    // here (full-size texture setup, deep refraction), which says nothing about bad input.
    std::vector<fs::path> seeds =
        seedsOf(kSource / "examples", "(?!textured|frosted-glass).*\\.json");
    for (const fs::path& p : seedsOf(kSource / "tests" / "bad_scenes", ".*\\.json"))
      seeds.push_back(p);
    // Few cases of each bad scene (already bad), more of the examples.
    for (size_t i = 0; i < seeds.size(); ++i) {
      const bool example = seeds[i].parent_path().filename() == "examples";
      const int share = example ? std::max(1, count * 2 / 3 / 10) : 2;
      for (Case& c : textMutations(seeds[i].filename().string(), absolutePaths(readFile(seeds[i])),
                                   rng, share, true, i == 0))
        s.cases.push_back(std::move(c));
    }
  } else if (name == "recipe") {
    k.inputName = "case.json";
    k.outputName = "out.exr";
    k.args = [](const fs::path& in, const fs::path& out) {
      return std::vector<std::string>{"comp",       "in.exr", "--recipe",  in.string(), "-o",
                                      out.string(), "-q",     "--threads", "1"};
    };
    k.valid = isExr;
    perSeed(seedsOf(corpus / "recipe", "seed-.*"),
            [&](const std::string& n, const std::string& b, int c) {
              return textMutations(n, b, rng, c, true, n == first);
            });
    s.prepare = [render](const fs::path& dir) { fs::copy_file(render, dir / "in.exr"); };
  } else if (name == "thresholds") {
    k.inputName = "case.json";
    k.outputName = "report.json";
    k.args = [](const fs::path& in, const fs::path& out) {
      return std::vector<std::string>{"diff",      "in.exr", "in.exr",     "--config",
                                      in.string(), "--json", out.string(), "-q"};
    };
    k.valid = [](const std::string& json) {
      return json.find("\"exitCode\": 0") != std::string::npos;
    };
    k.refused = {5};  // diff's code for a bad --config (its 2 means "failed")
    perSeed(seedsOf(corpus / "thresholds", "seed-.*"),
            [&](const std::string& n, const std::string& b, int c) {
              return textMutations(n, b, rng, c, true, n == first);
            });
    s.prepare = [render](const fs::path& dir) { fs::copy_file(render, dir / "in.exr"); };
  } else if (name == "gltf") {
    // A glTF file as the whole scene: the field checks, GLB-less text, deep nesting.
    k.inputName = "case.gltf";
    k.outputName = "out.exr";
    k.args = renderSmall;
    k.valid = isExr;
    perSeed(seedsOf(corpus / "gltf", "seed-.*\\.gltf"),
            [&](const std::string& n, const std::string& b, int c) {
              return textMutations(n, b, rng, c, true, n == first);
            });
    // Deep nesting inside the document, where tinygltf converts it recursively (it
    // overflowed the stack): 100 000 arrays as the root's `extras`.
    const std::string seed = readFile(corpus / "gltf" / "seed-triangle.gltf");
    s.cases.push_back({"seed-triangle.gltf: extras nested 100000 deep",
                       "{\"extras\": " + std::string(100000, '[') + std::string(100000, ']') + "," +
                           seed.substr(seed.find('{') + 1)});
  } else {
    std::fprintf(stderr,
                 "unknown kind '%s' (exr, exr-diff, obj, scene, recipe, thresholds, gltf)\n",
                 name.c_str());
    std::exit(2);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s KIND [COUNT] (kinds: exr exr-diff obj scene recipe thresholds gltf)\n",
                 argv[0]);
    return 2;
  }
  const std::string kindName = argv[1];
  const int count = argc > 2 ? std::atoi(argv[2]) : 240;
  // passforge loads OpenImageIO on first use (io/oiio_loader.h): load it here, once, so the
  // children inherit it instead of each spending ~0.5 s loading its 258 libraries.
  pf::oiioLibrary();
  std::mt19937 rng(20240615u);  // fixed: the same cases every run
  Setup setup = makeKind(kindName, count, rng);
  const fs::path work =
      fs::temp_directory_path() / fmt::format("passforge-bad-{}-{}", kindName, getpid());
  fs::remove_all(work);

  int passed = 0, failed = 0, accepted = 0, refused = 0;
  double slowest = 0;
  long biggestKb = 0;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < setup.cases.size(); ++i) {
    const Case& c = setup.cases[i];
    const fs::path dir = work / std::to_string(i);
    fs::create_directories(dir);
    const fs::path input = dir / setup.kind.inputName;
    const fs::path output = dir / (setup.kind.outputName.empty() ? "-" : setup.kind.outputName);
    std::string bytes = c.bytes;
    if (setup.kind.inputName == "case.obj") {  // an OBJ seed carries its MTL after "#MTL"
      const size_t split = bytes.find("\n#MTL\n");
      writeFile(dir / "fuzz.mtl", split == std::string::npos ? "" : bytes.substr(split + 6));
      if (split != std::string::npos) bytes.resize(split + 1);
    }
    writeFile(input, bytes);
    if (kindName == "exr-diff") {
      const size_t bar = c.name.find(" | ");
      fs::copy_file(c.name.substr(5, bar - 5), dir / "seed.exr");
    }
    if (setup.prepare) setup.prepare(dir);
    std::set<std::string> before;
    for (const auto& e : fs::directory_iterator(dir)) before.insert(e.path().filename().string());

    const Outcome o = runPassforge(setup.kind.args(input, output), dir);
    const std::string err = readFile(dir / "stderr.txt");
    std::vector<std::string> problems;
    if (o.timedOut) problems.push_back(fmt::format("still running after {} s", kTimeoutSeconds));
    if (o.signal)
      problems.push_back(fmt::format("killed by signal {} ({})", o.signal, strsignal(o.signal)));
    const long limitKb =
        kMemoryBytes / 1024 * (kAddressSanitizer ? 3 : 1);  // ASan's shadow and redzones
    if (o.maxRssKb > limitKb) problems.push_back(fmt::format("peak RSS {} MB", o.maxRssKb / 1024));
    std::vector<std::string> extra;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string f = e.path().filename().string();
      if (!before.count(f) && f != "stdout.txt" && f != "stderr.txt" &&
          (setup.kind.outputName.empty() || f != setup.kind.outputName))
        extra.push_back(f);
    }
    if (!o.signal && !o.timedOut) {
      const bool toStdout = setup.kind.outputName.empty();
      if (setup.kind.accepted.count(o.code)) {
        if (toStdout ? !setup.kind.valid(readFile(dir / "stdout.txt"))
                     : !fs::exists(output) || !setup.kind.valid(readFile(output)))
          problems.push_back(
              fmt::format("exit {} without a valid {}", o.code, setup.kind.outputName));
        ++accepted;
      } else if (setup.kind.refused.count(o.code)) {
        if (err.find("error") == std::string::npos)
          problems.push_back(fmt::format("exit {} without an error message", o.code));
        if (!toStdout && fs::exists(output))
          problems.push_back(
              fmt::format("exit {} but {} was written", o.code, setup.kind.outputName));
        ++refused;
      } else {
        problems.push_back(fmt::format("exit {}", o.code));
      }
    }
    if (!extra.empty()) problems.push_back("left " + extra.front());
    slowest = std::max(slowest, o.seconds);
    biggestKb = std::max(biggestKb, o.maxRssKb);
    if (std::getenv("PF_BAD_INPUT_VERBOSE"))
      std::printf("case %zu (%s): exit %d, %.2f s, %ld MB: %.200s\n", i, c.name.c_str(), o.code,
                  o.seconds, o.maxRssKb / 1024, err.c_str());
    if (problems.empty()) {
      ++passed;
      fs::remove_all(dir);
    } else {
      ++failed;
      std::string all;
      for (const std::string& p : problems) all += (all.empty() ? "" : "; ") + p;
      std::printf("FAIL case %zu (%s): %s\n  kept in %s\n  stderr: %.300s\n", i, c.name.c_str(),
                  all.c_str(), dir.c_str(), err.c_str());
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %zu cases, %d accepted (valid output), %d refused (message, no output); "
      "slowest %.2f s, peak RSS %ld MB, %.1f s in all\n",
      kindName.c_str(), setup.cases.size(), accepted, refused, slowest, biggestKb / 1024, total);
  std::printf("%d passed, %d failed\n", passed, failed);
  if (failed == 0) fs::remove_all(work);
  return failed == 0 ? 0 : 1;
}
