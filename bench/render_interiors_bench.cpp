// Whole-process wall time of `ruleta render` on Bitterli's interiors against pbrt-v4's (issue
// 26's measurement: 64 spp, the references' resolutions, 2 threads, the scenes' own maxdepth).
// pbrt-v4 cannot be built here, so its times are the ones measured on a quiet machine of this
// kind (kPbrtSeconds); each scene runs `--runs` times, interleaved scene by scene, and the table
// gives the fastest and the median run — the machine is shared, and the fastest run is the one
// least disturbed by others. Scenes come from ../shared/scenes (RULETA_SHARED_SCENES moves
// them) and are skipped when absent.
//
//   build/bench/render_interiors_bench [--runs 5] [--threads 2] [--results FILE]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct InteriorScene {
  const char* name;
  int width, height;
  double pbrt_seconds;  // pbrt-v4, 2 threads, 64 spp, whole process
};

constexpr InteriorScene kScenes[] = {
    {"classroom", 240, 135, 11.19},
    {"coffee", 160, 200, 6.72},
    {"material-testball", 240, 135, 2.39},
};

struct Run {
  double wall = 0.0, cpu = 0.0;
  int status = -1;
};

// fork/exec of argv, its wall time and its user + system CPU time (wait4's rusage).
Run run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  Run r;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
          1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, threads = 2;
  std::string results;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--results" && i + 1 < argc) {
      results = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--runs N] [--threads N] [--results FILE]\n", argv[0]);
      return 2;
    }
  }
  const char* env = std::getenv("RULETA_SHARED_SCENES");
  const std::filesystem::path scenes = env ? env : RULETA_SHARED_SCENES;
  const std::string exe = RULETA_EXE;
  struct Row {
    const InteriorScene* scene;
    std::vector<double> wall, cpu;
  };
  std::vector<Row> rows;
  for (const InteriorScene& s : kScenes)
    if (std::filesystem::exists(scenes / s.name / "scene-v4.pbrt"))
      rows.push_back({&s, {}, {}});
    else
      std::printf("skipped %s: no %s\n", s.name, (scenes / s.name).c_str());
  const std::string out = (std::filesystem::temp_directory_path() / "ruleta-interior.exr").string();
  for (int round = 0; round < runs; ++round)
    for (Row& row : rows) {
      const InteriorScene& s = *row.scene;
      const Run r = run({exe, "render", (scenes / s.name / "scene-v4.pbrt").string(), "--spp", "64",
                         "--resolution", std::to_string(s.width) + "x" + std::to_string(s.height),
                         "--threads", std::to_string(threads), "--outfile", out, "--quiet"});
      if (r.status != 0) {
        std::fprintf(stderr, "%s: ruleta exited with %d\n", s.name, r.status);
        return 1;
      }
      row.wall.push_back(r.wall);
      row.cpu.push_back(r.cpu);
    }
  std::ostringstream table;
  table << "| scene | resolution | pbrt-v4 | Ruleta fastest | Ruleta median | CPU median | "
           "pbrt-v4 ÷ Ruleta (fastest, median) |\n|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    const InteriorScene& s = *row.scene;
    const double fastest = *std::min_element(row.wall.begin(), row.wall.end());
    const double med = median(row.wall);
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %s | %d×%d | %.2f s | %.2f s | %.2f s | %.2f s | %.2f×, %.2f× |\n", s.name,
                  s.width, s.height, s.pbrt_seconds, fastest, med, median(row.cpu),
                  s.pbrt_seconds / fastest, s.pbrt_seconds / med);
    table << line;
  }
  table << "\n64 spp, " << threads << " threads, " << runs
        << " runs per scene, whole process (parse, build, render, write).\n";
  std::fputs(table.str().c_str(), stdout);
  if (!results.empty())
    std::ofstream(results) << "# Bitterli's interiors: Ruleta against pbrt-v4\n\n"
                           << "`build/bench/render_interiors_bench --results " << results << "`\n\n"
                           << table.str();
  return 0;
}
