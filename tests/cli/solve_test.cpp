// ruleta solve, run as a program: exit codes, one-line errors, and the --json contract.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace {

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `ruleta <args>` through the shell, capturing stdout and stderr separately.
CliRun ruleta(const std::string& args) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "solve_test_" + std::to_string(getpid()) + "_" +
                           std::to_string(counter++);
  const std::string cmd =
      std::string("'") + RULETA_EXE + "' " + args + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// A minimal JSON reader (objects, arrays, strings, numbers, literals): enough to check that
// the output parses and to read its fields. Throws std::runtime_error on malformed input.
struct Json {
  std::variant<std::nullptr_t, bool, double, std::string, std::vector<Json>,
               std::map<std::string, Json>>
      v;
  bool is_number() const { return std::holds_alternative<double>(v); }
  bool is_array() const { return std::holds_alternative<std::vector<Json>>(v); }
  double number() const { return std::get<double>(v); }
  const std::vector<Json>& array() const { return std::get<std::vector<Json>>(v); }
  const std::map<std::string, Json>& object() const {
    return std::get<std::map<std::string, Json>>(v);
  }
  const Json& at(const std::string& k) const { return object().at(k); }
  bool has(const std::string& k) const { return object().count(k) > 0; }
};

class JsonParser {
 public:
  explicit JsonParser(std::string s) : s_(std::move(s)) {}
  Json parse() {
    Json j = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return j;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("json: " + what + " at offset " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        ++i_;
        if (i_ >= s_.size()) fail("bad escape");
        if (s_[i_] == 'u') {
          out += '?';
          i_ += 4;
        } else {
          out += s_[i_];
        }
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }
  Json value() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      std::map<std::string, Json> m;
      if (eat('}')) return {m};
      do {
        ws();
        std::string k = string();
        expect(':');
        m[k] = value();
      } while (eat(','));
      expect('}');
      return {m};
    }
    if (c == '[') {
      ++i_;
      std::vector<Json> a;
      if (eat(']')) return {a};
      do a.push_back(value());
      while (eat(','));
      expect(']');
      return {a};
    }
    if (c == '"') return {string()};
    for (const char* lit : {"null", "true", "false"})
      if (s_.compare(i_, std::strlen(lit), lit) == 0) {
        i_ += std::strlen(lit);
        if (lit[0] == 'n') return {nullptr};
        return {lit[0] == 't'};
      }
    std::size_t used = 0;
    double d = 0;
    try {
      d = std::stod(s_.substr(i_), &used);
    } catch (const std::exception&) {
      fail("bad value");
    }
    i_ += used;
    return {d};
  }
  std::string s_;
  std::size_t i_ = 0;
};

Json parse_json(const std::string& s) { return JsonParser(s).parse(); }

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

void expect_usage_error(const std::string& args, const std::string& fragment) {
  SCOPED_TRACE(args);
  const CliRun r = ruleta("solve " + args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(SolveCli, BadInputIsOneLineAndExitCodeTwo) {
  expect_usage_error("--source 1 --at 0.5", "--kernel");
  expect_usage_error("--kernel 0.5 --at 0.5", "--source");
  expect_usage_error("--kernel 0.5 --source 1", "--at");
  expect_usage_error("--kernel 'z*0.5' --source 1 --at 0.5", "unknown variable 'z'");
  expect_usage_error("--kernel '0.5*(' --source 1 --at 0.5", "--kernel");
  expect_usage_error("--kernel 0.5 --source 'x2' --at 0.5", "'x2'");
  expect_usage_error("--kernel 0.5 --source 1 --at 1.5", "outside the domain");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5,abc", "not a finite number");
  expect_usage_error("--kernel 0.5 --source 1 --dim 2 --at 0.5,0.5,0.5", "dimension 2");
  expect_usage_error("--kernel 0.5 --source 1 --dim 4 --at 0.5", "--dim");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --method magic", "unknown method 'magic'");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --walks -3", "--walks");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --survival 1.5", "--survival");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --method adjoint", "--functional");
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --functional x", "not both");
  expect_usage_error("--kernel '1/(x-y)' --source 1 --at 0.5", "not finite");
}

// Options the method does not read, checked against the method table (cli/solve_methods.h);
// each of these ran before and ignored the option.
TEST(SolveCli, OptionsTheMethodDoesNotReadAreErrors) {
  const std::string p = "--kernel 0.5 --source 1 --at 0.5 ";
  expect_usage_error(p + "--method nystrom --walks 100",
                     "--walks does not apply to --method nystrom");
  expect_usage_error(p + "--method nystrom --seed 2", "--seed does not apply to --method nystrom");
  expect_usage_error(p + "--method nystrom --nthreads 2",
                     "--threads does not apply to --method nystrom");
  expect_usage_error(p + "--nodes 8",
                     "--nodes applies to --method nystrom only (the method is roulette)");
  expect_usage_error(
      p + "--method subcritical --survival 0.5",
      "--survival applies to --method roulette, nee and adjoint only (the method is subcritical)");
  expect_usage_error(p + "--method nee --length 3",
                     "--length applies to --method series only (the method is nee)");
  expect_usage_error(p + "--method roulete", "unknown method 'roulete' (did you mean 'roulette'?)");
}

// The seed rule of every subcommand, and --nthreads for --threads.
TEST(SolveCli, OneSeedRuleAndThreadsAlias) {
  expect_usage_error("--kernel 0.5 --source 1 --at 0.5 --seed -1",
                     "--seed must be a whole number ≥ 0");
  const CliRun a =
      ruleta("solve --kernel 0.5 --source x --at 0.5 --walks 1e4 --seed 1e3 --nthreads 2 --json");
  const CliRun b =
      ruleta("solve --kernel 0.5 --source x --at 0.5 --walks 10000 --seed 1000 --threads 1 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(parse_json(a.out).at("estimate").number(), parse_json(b.out).at("estimate").number());
}

TEST(SolveCli, DivergentKernelsAreAClearError) {
  expect_usage_error("--kernel 1.5 --source 1 --at 0.5 --method subcritical", "not subcritical");
  expect_usage_error("--kernel 2 --source 1 --at 0.5 --walks 10", "does not converge");
  expect_usage_error("--kernel 1 --source 1 --at 0.5 --method nystrom", "singular");
  // A fixed survival cannot see the weights explode: the row norm is checked up front.
  expect_usage_error("--kernel 2 --source 1 --at 0.5 --method roulette --survival 0.5",
                     "fixed --survival");
  expect_usage_error("--kernel '1.2*x' --source 1 --at 0.5 --method nee --survival 0.7",
                     "fixed --survival");
}

// The Pareto tail shape of the walks' scores (mc/pareto_tail.h). K = 0.5, g = x^−1.2: a walk
// from x0 = 0.5 scores g(x0) + (weight)·g(y) + …, with y uniform, so its tail is y^−1.2's, Pareto
// with k = 1.2 (the solution f(x0) = ∞). With 10⁵ walks the fit's sd is 2.2/√948 = 0.07, so k̂ ≥
// 0.7 holds with 7 sd to spare, and the warning must come; g = x (bounded) must give k̂ < 0.5
// (measured 0.05: a walk's length is geometric, so its score's tail is exponential, k = 0) and no
// warning. The same k̂ for 1 and 2 threads.
TEST(SolveCli, HeavyTailedScoresWarn) {
  const CliRun heavy =
      ruleta("solve --kernel 0.5 --source 'x^-1.2' --at 0.5 --walks 100000 --json --threads 1");
  ASSERT_EQ(heavy.code, 0) << heavy.err;
  const double k = parse_json(heavy.out).at("tail_shape").number();
  EXPECT_GE(k, 0.7) << heavy.out;
  EXPECT_NE(heavy.err.find("heavy tail"), std::string::npos) << heavy.err;
  const CliRun two =
      ruleta("solve --kernel 0.5 --source 'x^-1.2' --at 0.5 --walks 100000 --json --threads 2");
  EXPECT_EQ(parse_json(two.out).at("tail_shape").number(), k);
  const CliRun light = ruleta("solve --kernel 0.5 --source x --at 0.5 --walks 100000 --json");
  ASSERT_EQ(light.code, 0) << light.err;
  EXPECT_LT(parse_json(light.out).at("tail_shape").number(), 0.5) << light.out;
  EXPECT_EQ(light.err.find("heavy tail"), std::string::npos) << light.err;
}

// K = 0.5, g = x: f = x + 1/2 at every point. Each method's --json output parses, has the
// required keys, and (unbiased methods) is within 5σ of the exact value; false alarm
// ≤ 5.7e-7 per check, 8 checks → ≤ 4.6e-6 for this test (Šidák/Bonferroni).
TEST(SolveCli, JsonOutputOfEveryMethod) {
  for (const std::string method : {"roulette", "subcritical", "nee", "series", "nystrom"}) {
    SCOPED_TRACE(method);
    const CliRun r = ruleta("solve --kernel 0.5 --source x --at 0.25 --json --method " + method +
                            (method == "series" ? " --length 40" : "") +
                            (method == "nystrom" ? "" : " --walks 20000"));
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = parse_json(r.out);
    for (const char* key : {"method", "estimate", "stderr", "walks", "mean_length", "seconds"})
      EXPECT_TRUE(j.has(key)) << key << " missing in " << r.out;
    ASSERT_TRUE(j.at("estimate").is_number()) << r.out;
    const double est = j.at("estimate").number(), se = j.at("stderr").number();
    if (method == "nystrom") {
      EXPECT_NEAR(est, 0.75, 1e-12);
    } else if (method == "series") {
      EXPECT_NEAR(est, 0.75, 5 * se + 0.5 * std::pow(0.5, 40));
    } else {
      EXPECT_LE(std::abs(est - 0.75), 5 * se) << r.out;
      EXPECT_GT(se, 0.0);
      EXPECT_EQ(j.at("walks").number(), 20000);
      EXPECT_GT(j.at("mean_length").number(), 0.5);
    }
  }
  // Functional ⟨x, f⟩ = 1/3 + 1/4 by the adjoint walk and by uniform starts.
  for (const std::string method : {"adjoint", "roulette"}) {
    const CliRun r = ruleta(
        "solve --kernel 0.5 --source x --functional x --walks 40000 --json --method " + method);
    ASSERT_EQ(r.code, 0) << r.err;
    const Json j = parse_json(r.out);
    EXPECT_LE(std::abs(j.at("estimate").number() - 7.0 / 12.0), 5 * j.at("stderr").number())
        << r.out;
  }
}

// Several points in 2-D: arrays; the separable product kernel K = 0.8(1+x₁)(1+x₂)y₁y₂, g = 1
// has f = 1 + c(1+x₁)(1+x₂), c = 0.2/(1 − 0.8·25/36). 3 checks at 5σ.
TEST(SolveCli, SeveralPointsIn2DGiveArrays) {
  const CliRun r = ruleta(
      "solve --dim 2 --kernel '0.8*(1+x1)*(1+x2)*y1*y2' --source 1 --at 0.1:0.9,0.5:0.5,1:0 "
      "--walks 20000 --seed 3 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = parse_json(r.out);
  ASSERT_TRUE(j.at("estimate").is_array());
  const auto& est = j.at("estimate").array();
  const auto& se = j.at("stderr").array();
  ASSERT_EQ(est.size(), 3u);
  const double c = 0.2 / (1.0 - 0.8 * 25.0 / 36.0);
  const double pts[3][2] = {{0.1, 0.9}, {0.5, 0.5}, {1.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    const double exact = 1.0 + c * (1 + pts[i][0]) * (1 + pts[i][1]);
    EXPECT_LE(std::abs(est[i].number() - exact), 5 * se[i].number()) << r.out;
  }
  // The same points grouped two numbers at a time give the same bits.
  const CliRun grouped = ruleta(
      "solve --dim 2 --kernel '0.8*(1+x1)*(1+x2)*y1*y2' --source 1 --at 0.1,0.9,0.5,0.5,1,0 "
      "--walks 20000 --seed 3 --json --threads 1");
  ASSERT_EQ(grouped.code, 0) << grouped.err;
  EXPECT_EQ(parse_json(grouped.out).at("estimate").array()[1].number(), est[1].number());
}

// The layout of `integrate`: method, then per point the estimate to the precision of its error
// and its 95 % interval, then samples and time; nystrom, deterministic, has no interval.
TEST(SolveCli, HumanOutputHasTheLayoutOfIntegrate) {
  const CliRun r = ruleta("solve --kernel 0.5 --source x --at 0.25,0.75 --walks 10000");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::regex block(
      "method      roulette \\(survival from the weight\\), dim 1\n"
      "estimate    f\\(0\\.25\\) = 0\\.7[0-9]+\\([0-9]{2}\\) \\(standard error 0\\.00[0-9]+\\)\n"
      "95% CI      \\[0\\.7[0-9]+, 0\\.7[0-9]+\\]\n"
      "estimate    f\\(0\\.75\\) = 1\\.2[0-9]+\\([0-9]{2}\\) \\(standard error 0\\.00[0-9]+\\)\n"
      "95% CI      \\[1\\.2[0-9]+, 1\\.2[0-9]+\\]\n"
      "samples     10000 walks per point \\(mean walk length [0-9.]+\\)\n"
      "time        [0-9.e-]+ s, [0-9.]+ [kMG]? ?walks/s\n");
  EXPECT_TRUE(std::regex_match(r.out, block)) << r.out;
  const CliRun n = ruleta("solve --kernel 0.5 --source x --at 0.25 --method nystrom");
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_NE(n.out.find("samples     none: deterministic quadrature\n"), std::string::npos) << n.out;
  EXPECT_EQ(n.out.find("95% CI"), std::string::npos) << n.out;
}

// JSON: the 95 % interval per point, value ∓ 1.959964·stderr (normal: the walks are iid).
TEST(SolveCli, JsonHasTheIntervalPerPoint) {
  const CliRun r = ruleta("solve --kernel 0.5 --source x --at 0.25,0.75 --walks 10000 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = parse_json(r.out);
  for (std::size_t i = 0; i < 2; ++i) {
    const double v = j.at("estimate").array()[i].number(), se = j.at("stderr").array()[i].number();
    const auto& ci = j.at("ci95").array()[i].array();
    EXPECT_DOUBLE_EQ(ci[0].number(), v - 1.959963984540054 * se);
    EXPECT_DOUBLE_EQ(ci[1].number(), v + 1.959963984540054 * se);
  }
  EXPECT_FALSE(
      parse_json(ruleta("solve --kernel 0.5 --source x --at 0.25 --method nystrom --json").out)
          .has("ci95"));
}

TEST(SolveCli, HumanOutput) {
  const CliRun r = ruleta("solve --kernel 'exp(-abs(x-y))/4' --source 1 --at 0,0.5 --walks 5000");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("f(0) = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("f(0.5) = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(standard error "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("walks/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean walk length"), std::string::npos) << r.out;
}

}  // namespace
