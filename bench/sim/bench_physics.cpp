// bench_physics ROBOT.yaml [--rounds R] [--episodes K] SETTING...: what cheaper solver settings buy,
// measured side by side in one run (docs/performance.md, "Cheaper physics settings").
//   SETTING: keys of the robot file's `physics:` block as key=value[,key=value...], e.g.
//   tolerance=1e-6, iterations=10, solver=pgs or solver=cg,iterations=10; each is applied over the
//   robot file's own settings (RobotModel::with_physics). The robot file as it is ("default") comes
//   first.
// Each round runs, for the default and then every setting in turn (A B C ... A B C ...), the
// reference gait K times and K random controllers on one thread, and times them by the CPU time the
// process got; a setting's ratio is its physics steps per CPU-second over the default's in the same
// round, and the median over the rounds is printed. Then what each setting changes: the reference
// gait's speed and safety, and over the random controllers the share whose validity flips and the
// median and largest |change| of speed and safety (controllers valid under both), and the mean
// solver iterations per step (an untimed pass). Nothing here is a unit test.

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/sim/evaluator.hpp"
#include "safeite/sim/physics_options.hpp"
#include "safeite/sim/robot_model.hpp"

namespace {

using namespace safeite;

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "tolerance=1e-6,solver=pgs" as the `physics:` mapping it stands for.
sim::PhysicsOptions parse_setting(const std::string& text) {
  std::string yaml = "{";
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidArgument("setting '" + text + "': expected key=value, got '" + item + "'");
    yaml += (yaml.size() > 1 ? ", " : "") + item.substr(0, eq) + ": " + item.substr(eq + 1);
    start = end + 1;
  }
  return sim::PhysicsOptions::from_config(config::Node::parse(yaml + "}", "setting '" + text + "'"));
}

struct Setting {
  std::string name;
  sim::RobotModel robot;
  std::unique_ptr<sim::Evaluator> evaluator;
  std::vector<double> ratios;                    // steps per CPU-s over the default's, per round
  std::vector<double> steps_per_cpu_s;           // per round
  std::vector<sim::EvaluationResult> reference;  // first round's
  std::vector<sim::EvaluationResult> random;     // first round's
  double solver_iterations = 0;                  // mean per step (mean_solver_iterations)
};

// One round of a setting: the reference gait `k` times then the random controllers; steps per CPU-s.
double run_round(Setting& s, const std::vector<double>& reference, const std::vector<std::vector<double>>& xs,
                 int k) {
  const double settle_steps = std::round(s.robot.config().episode.settle / s.robot.model()->opt.timestep);
  std::vector<sim::EvaluationResult> ref, rnd;
  const double cpu0 = process_cpu_seconds();
  for (int i = 0; i < k; ++i) ref.push_back(s.evaluator->evaluate(reference));
  for (const auto& x : xs) rnd.push_back(s.evaluator->evaluate(x));
  const double cpu = process_cpu_seconds() - cpu0;
  double steps = 0;
  // settling is simulated once per evaluator (in the warm-up), later episodes copy its state
  for (const auto* rs : {&ref, &rnd}) {
    for (const auto& r : *rs) steps += static_cast<double>(r.steps) - settle_steps;
  }
  if (s.reference.empty()) s.reference = ref, s.random = rnd;
  return steps / cpu;
}

// Mean constraint-solver iterations per measured step (mjData.solver_iter) over the reference gait
// and the random controllers: an untimed pass with a step observer.
double mean_solver_iterations(Setting& s, const std::vector<double>& reference,
                              const std::vector<std::vector<double>>& xs) {
  double iterations = 0, steps = 0;
  s.evaluator->set_step_observer([&](const mjModel&, const mjData& d) {
    iterations += d.solver_iter;
    steps += 1;
  });
  (void)s.evaluator->evaluate(reference);
  for (const auto& x : xs) (void)s.evaluator->evaluate(x);
  s.evaluator->set_step_observer(nullptr);
  return iterations / steps;
}

double maximum(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

// Over the random controllers: share whose validity differs from `base`, median and largest
// |d speed| and |d safety| (controllers valid under both).
void print_changes(const Setting& s, const Setting& base) {
  double flips = 0;
  std::vector<double> dv, ds;
  for (std::size_t i = 0; i < s.random.size(); ++i) {
    const auto& a = s.random[i];
    const auto& b = base.random[i];
    if (a.valid != b.valid) ++flips;
    if (a.valid && b.valid) {
      dv.push_back(std::fabs(a.speed - b.speed));
      ds.push_back(std::fabs(a.safety - b.safety));
    }
  }
  const auto& r = s.reference.front();
  const auto& r0 = base.reference.front();
  std::printf("%-28s %8.3f %+8.3f %9.3f %+9.3f %5s %9.0f%% %8.4f/%.4f %8.4f/%.4f %8.2f\n", s.name.c_str(),
              r.speed, r.speed - r0.speed, r.safety, r.safety - r0.safety, r.valid ? "yes" : "no",
              100 * flips / static_cast<double>(s.random.size()), median(dv), maximum(dv), median(ds),
              maximum(ds), s.solver_iterations);
}

void print_report(const std::vector<std::unique_ptr<Setting>>& settings) {
  std::printf("\n%-28s %14s %14s %17s\n", "setting", "steps/CPU-s", "ratio (median)", "ratio range");
  for (const auto& s : settings) {
    std::vector<double> r = s->ratios;
    std::sort(r.begin(), r.end());
    std::printf("%-28s %14.0f %14.3f %8.3f-%.3f\n", s->name.c_str(), median(s->steps_per_cpu_s), median(r),
                r.front(), r.back());
  }
  std::printf("\n%-28s %8s %8s %9s %9s %5s %10s %15s %15s %8s\n", "setting", "ref m/s", "change", "ref BW",
              "change", "valid", "rnd flips", "|d m/s| med/max", "|d BW| med/max", "iter/step");
  for (const auto& s : settings) print_changes(*s, *settings.front());
}

struct Args {
  std::string robot;
  int rounds = 5, episodes = 20;
  std::vector<std::string> settings;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--rounds" || arg == "--episodes") && i + 1 < argc) {
      (arg == "--rounds" ? a.rounds : a.episodes) = std::max(1, std::atoi(argv[++i]));
    } else if (a.robot.empty()) {
      a.robot = arg;
    } else {
      a.settings.push_back(arg);
    }
  }
  if (a.robot.empty())
    throw InvalidArgument(
        "usage: bench_physics ROBOT.yaml [--rounds R] [--episodes K] key=value[,key=value]...");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    const sim::RobotModel robot = sim::RobotModel::load(a.robot);
    if (robot.config().reference.empty()) throw InvalidArgument(a.robot + ": no reference gait");
    std::vector<std::vector<double>> xs;
    const Rng base(1);
    for (int i = 0; i < a.episodes; ++i) {
      Rng rng = base.split(static_cast<std::uint64_t>(i));
      std::vector<double> x(robot.num_params());
      for (double& v : x) v = rng.uniform();
      xs.push_back(x);
    }
    std::vector<std::unique_ptr<Setting>> settings;
    settings.push_back(std::make_unique<Setting>(Setting{"default", robot, nullptr, {}, {}, {}, {}, 0}));
    for (const auto& text : a.settings)
      settings.push_back(std::make_unique<Setting>(
          Setting{text, robot.with_physics(parse_setting(text)), nullptr, {}, {}, {}, {}, 0}));
    for (auto& s : settings) {
      s->evaluator = std::make_unique<sim::Evaluator>(s->robot);
      (void)s->evaluator->evaluate(robot.config().reference);  // warm-up: settles once
    }
    double load = -1;
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (std::fscanf(f, "%lf", &load) != 1) load = -1;
      std::fclose(f);
    }
    std::printf(
        "robot %s, load average before the run %.2f (1 min); %d rounds, each setting in turn: the "
        "reference gait x %d + %d random controllers, 1 thread, per CPU-second\n",
        robot.name().c_str(), load, a.rounds, a.episodes, a.episodes);
    for (int round = 0; round < a.rounds; ++round) {
      double base_rate = 0;
      for (auto& s : settings) {
        const double rate = run_round(*s, robot.config().reference, xs, a.episodes);
        if (s == settings.front()) base_rate = rate;
        s->steps_per_cpu_s.push_back(rate);
        s->ratios.push_back(rate / base_rate);
      }
    }
    for (auto& s : settings) s->solver_iterations = mean_solver_iterations(*s, robot.config().reference, xs);
    print_report(settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_physics: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
